#include "frame_pixels.h"

#include <fmt/format.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "leo/core/error.h"
#include "leo/core/srgb.h"

namespace leo::eventcam {

std::vector<float> eightBitTable(const FrameSourceOptions& o) {
  std::vector<float> table(256);
  for (int v = 0; v < 256; ++v) {
    const double encoded = v / 255.0;
    const double linear = o.linear ? encoded : srgbToLinear(encoded);
    table[static_cast<size_t>(v)] = static_cast<float>(255.0 * linear * o.cd_m2_per_count);
  }
  return table;
}

namespace {

std::vector<float> resizePlane(const std::vector<float>& plane, int w, int h, int channels, int to_w, int to_h) {
  const cv::Mat from(h, w, CV_32FC(channels), const_cast<float*>(plane.data()));
  std::vector<float> out(static_cast<size_t>(to_w) * static_cast<size_t>(to_h) * static_cast<size_t>(channels));
  cv::Mat to(to_h, to_w, CV_32FC(channels), out.data());
  // Area averaging when shrinking (what a lens and larger pixels do), bilinear when enlarging.
  cv::resize(from, to, to.size(), 0.0, 0.0, to_w < w || to_h < h ? cv::INTER_AREA : cv::INTER_LINEAR);
  return out;
}

DecodedFrame assembleFrame(const ChannelPick& lum, const std::vector<float>& lum_values, const ChannelPick& rgb,
                           const std::vector<float>& rgb_values, std::size_t n, const FrameSourceOptions& o) {
  DecodedFrame f;
  f.luminance_cd_m2.resize(n);
  const auto stride = static_cast<size_t>(lum.count);
  for (size_t i = 0; i < n; ++i) {
    const float* p = &lum_values[i * stride];
    f.luminance_cd_m2[i] = lum.y >= 0 ? p[lum.y] : luminanceOfLinearRgb(p[lum.r], p[lum.g], p[lum.b]);
  }
  if (!o.colour) return f;
  f.rgb.resize(3 * n);
  for (size_t i = 0; i < n; ++i) {
    if (rgb_values.empty()) {
      for (size_t c = 0; c < 3; ++c) f.rgb[3 * i + c] = f.luminance_cd_m2[i];
      continue;
    }
    const float* p = &rgb_values[i * static_cast<size_t>(rgb.count)];
    f.rgb[3 * i] = p[rgb.r], f.rgb[3 * i + 1] = p[rgb.g], f.rgb[3 * i + 2] = p[rgb.b];
  }
  return f;
}

}  // namespace

DecodedFrame decodePickedChannels(const std::vector<std::vector<std::string>>& parts, int grey_part, int w, int h,
                                  const FrameSourceOptions& o, const std::string& what,
                                  const std::function<std::vector<float>(const ChannelPick&)>& read) {
  const ChannelPick lum = pickLuminance(parts, o.channel, grey_part, what);
  const std::vector<float> lum_values = read(lum);
  // Luminance from R G B has read them already.
  const ChannelPick rgb = o.colour ? (lum.y < 0 ? lum : pickRgb(parts)) : ChannelPick{};
  std::vector<float> rgb_values;
  if (o.colour && rgb.part >= 0) rgb_values = lum.y < 0 ? lum_values : read(rgb);
  return fitToSensor(assembleFrame(lum, lum_values, rgb, rgb_values, static_cast<size_t>(w) * static_cast<size_t>(h), o), w, h, o, what);
}

DecodedFrame fitToSensor(DecodedFrame frame, int w, int h, const FrameSourceOptions& o, const std::string& what) {
  if (w == o.width && h == o.height) return frame;
  if (!o.resize)
    throw InputError(fmt::format("{}: frame is {} x {}, the sensor {} x {} (pass --resize to scale frames to the sensor, as v2e does)",
                                 what, w, h, o.width, o.height));
  frame.luminance_cd_m2 = resizePlane(frame.luminance_cd_m2, w, h, 1, o.width, o.height);
  if (!frame.rgb.empty()) frame.rgb = resizePlane(frame.rgb, w, h, 3, o.width, o.height);
  return frame;
}

DecodedFrame decodeBgr8(const std::uint8_t* bgr, int w, int h, std::size_t row_bytes, const std::vector<float>& table,
                        const FrameSourceOptions& o, const std::string& what) {
  DecodedFrame f;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  f.luminance_cd_m2.resize(n);
  if (o.colour) f.rgb.resize(3 * n);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* row = bgr + static_cast<size_t>(y) * row_bytes;
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x);
      const float b = table[row[3 * x]], g = table[row[3 * x + 1]], r = table[row[3 * x + 2]];
      f.luminance_cd_m2[i] = luminanceOfLinearRgb(r, g, b);
      if (o.colour) f.rgb[3 * i] = r, f.rgb[3 * i + 1] = g, f.rgb[3 * i + 2] = b;
    }
  }
  return fitToSensor(std::move(f), w, h, o, what);
}

}  // namespace leo::eventcam
