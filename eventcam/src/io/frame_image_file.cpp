// One image file as a frame. A many-channel EXR costs what its luminance costs only when that
// channel has a part of its own (a run's frames do): OpenEXR decompresses whole scanline blocks of a
// part, so the part holding the channel is found first and only that channel range is read.
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "frame_pixels.h"
#include "leo/core/error.h"
#include "leo/eventcam/io/frame_source.h"

namespace leo::eventcam {
namespace {

// Where the luminance (and, for colour, R G B) live: a part and channel indices in it.
struct ChannelPick {
  int part = -1;
  int first = 0, count = 0;        // the channel range read
  int y = -1, r = -1, g = -1, b = -1;  // indices within the range; y < 0: luminance from r g b
};

int indexOf(const OIIO::ImageSpec& spec, const std::string& name) {
  const auto& names = spec.channelnames;
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::string channelList(OIIO::ImageInput& in) {
  std::string list;
  for (int part = 0; in.seek_subimage(part, 0); ++part)
    for (const auto& name : in.spec().channelnames) list += (list.empty() ? "" : " ") + name;
  return list;
}

ChannelPick range(int part, std::initializer_list<int> channels) {
  ChannelPick p;
  p.part = part;
  p.first = *std::min_element(channels.begin(), channels.end());
  p.count = *std::max_element(channels.begin(), channels.end()) - p.first + 1;
  return p;
}

ChannelPick pickRgb(OIIO::ImageInput& in) {
  for (int part = 0; in.seek_subimage(part, 0); ++part) {
    const int r = indexOf(in.spec(), "R"), g = indexOf(in.spec(), "G"), b = indexOf(in.spec(), "B");
    if (r >= 0 && g >= 0 && b >= 0) {
      ChannelPick p = range(part, {r, g, b});
      p.r = r - p.first, p.g = g - p.first, p.b = b - p.first;
      return p;
    }
  }
  return {};
}

ChannelPick pickLuminance(OIIO::ImageInput& in, const std::string& wanted, const std::string& what) {
  const std::string name = wanted.empty() ? "Y" : wanted;
  for (int part = 0; in.seek_subimage(part, 0); ++part)
    if (const int c = indexOf(in.spec(), name); c >= 0) {
      ChannelPick p = range(part, {c});
      p.y = 0;
      return p;
    }
  if (!wanted.empty()) throw InputError(fmt::format("{}: no channel '{}' (it has: {})", what, wanted, channelList(in)));
  if (ChannelPick p = pickRgb(in); p.part >= 0) return p;
  // A grey image (with or without alpha), or one unnamed channel.
  in.seek_subimage(0, 0);
  const OIIO::ImageSpec& spec = in.spec();
  if (spec.nchannels == 1 || (spec.nchannels == 2 && spec.alpha_channel == 1)) {
    ChannelPick p = range(0, {0});
    p.y = 0;
    return p;
  }
  throw InputError(fmt::format("{}: expected a Y channel, R G B, or one grey channel, got {} (name one with --channel)", what, channelList(in)));
}

// The channel range of the pick's part as floats in cd/m².
std::vector<float> readRange(OIIO::ImageInput& in, const ChannelPick& p, const FrameSourceOptions& o, const std::string& what) {
  in.seek_subimage(p.part, 0);
  const OIIO::ImageSpec& spec = in.spec();
  const size_t n = static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height);
  std::vector<float> values(n * static_cast<size_t>(p.count));
  const OIIO::TypeDesc::BASETYPE base = static_cast<OIIO::TypeDesc::BASETYPE>(spec.format.basetype);
  if (base == OIIO::TypeDesc::UINT8) {
    // Through the table: sRGB decoding is not linear, so it needs the codes, not normalised floats.
    std::vector<std::uint8_t> codes(values.size());
    if (!in.read_image(p.part, 0, p.first, p.first + p.count, OIIO::TypeDesc::UINT8, codes.data()))
      throw InputError(what + ": truncated or corrupt image: " + in.geterror());
    const std::vector<float> table = eightBitTable(o);
    for (size_t i = 0; i < codes.size(); ++i) values[i] = table[codes[i]];
    return values;
  }
  if (!in.read_image(p.part, 0, p.first, p.first + p.count, OIIO::TypeDesc::FLOAT, values.data()))
    throw InputError(what + ": truncated or corrupt image: " + in.geterror());
  if (base != OIIO::TypeDesc::FLOAT && base != OIIO::TypeDesc::HALF && base != OIIO::TypeDesc::DOUBLE) {
    // Integer formats come back normalised to [0, 1]: back to (linear) counts, then cd/m².
    const double scale = o.cd_m2_per_count * (std::pow(2.0, 8.0 * static_cast<double>(spec.format.size())) - 1.0);
    for (auto& v : values) v = static_cast<float>(static_cast<double>(v) * scale);
  }
  return values;
}

}  // namespace

DecodedFrame decodeImageFile(const std::filesystem::path& file, const FrameSourceOptions& o) {
  const std::string what = file.string();
  auto in = OIIO::ImageInput::open(what);
  if (!in) throw InputError(what + ": cannot read image: " + OIIO::geterror());
  const int w = in->spec().width, h = in->spec().height;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  const ChannelPick lum = pickLuminance(*in, o.channel, what);
  in->seek_subimage(lum.part, 0);
  if (in->spec().width != w || in->spec().height != h) throw InputError(what + ": parts of different sizes");
  const std::vector<float> values = readRange(*in, lum, o, what);
  DecodedFrame f;
  f.luminance_cd_m2.resize(n);
  const auto stride = static_cast<size_t>(lum.count);
  std::vector<float> rgb_values;
  const ChannelPick rgb = o.colour ? (lum.y < 0 ? lum : pickRgb(*in)) : ChannelPick{};
  if (o.colour && rgb.part >= 0) rgb_values = rgb.part == lum.part && rgb.first == lum.first && rgb.count == lum.count ? values : readRange(*in, rgb, o, what);
  for (size_t i = 0; i < n; ++i) {
    const float* p = &values[i * stride];
    f.luminance_cd_m2[i] = lum.y >= 0 ? p[lum.y] : luminanceOfLinearRgb(p[lum.r], p[lum.g], p[lum.b]);
  }
  if (o.colour) {
    // Without R G B, a grey frame: R = G = B = its luminance.
    f.rgb.resize(3 * n);
    for (size_t i = 0; i < n; ++i) {
      if (rgb_values.empty()) {
        for (size_t c = 0; c < 3; ++c) f.rgb[3 * i + c] = f.luminance_cd_m2[i];
        continue;
      }
      const float* p = &rgb_values[i * static_cast<size_t>(rgb.count)];
      f.rgb[3 * i] = p[rgb.r], f.rgb[3 * i + 1] = p[rgb.g], f.rgb[3 * i + 2] = p[rgb.b];
    }
  }
  return fitToSensor(std::move(f), w, h, o, what);
}

}  // namespace leo::eventcam
