#include "leo/render/frame.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "leo/core/image_file.h"
#include "leo/render/color.h"
#include "leo/core/error.h"

namespace leo::render {
namespace {
const std::vector<std::string> kChannels{"R", "G", "B", "Y", "depth.Z", "N.X", "N.Y", "N.Z", "objectId", "motion.U", "motion.V"};
}

Frame::Frame(int w, int h)
    : width(w),
      height(h),
      rgb(static_cast<size_t>(w) * static_cast<size_t>(h) * 3, 0.0f),
      luminance(static_cast<size_t>(w) * static_cast<size_t>(h), 0.0f),
      depth_m(luminance.size(), 0.0f),
      normal(rgb.size(), 0.0f),
      object_id(luminance.size(), 0),
      motion_px_s(2 * luminance.size(), 0.0f) {}

double meanSamplesPerPixel(const std::vector<std::uint32_t>& samples) {
  double sum = 0.0;
  for (std::uint32_t n : samples) sum += n;
  return samples.empty() ? 0.0 : sum / static_cast<double>(samples.size());
}

void writeFrameExr(const std::string& path, const Frame& f) {
  const size_t n = static_cast<size_t>(f.width) * static_cast<size_t>(f.height);
  std::vector<std::string> names(kChannels.begin() + 4, kChannels.end());
  const bool with_samples = f.samples.size() == n;
  if (with_samples) names.push_back("spp");
  const size_t first_mask = names.size();
  for (const auto& [name, mask] : f.masks) {
    if (mask.size() != n) throw std::invalid_argument("mask '" + name + "' does not match the frame size");
    names.push_back("mask." + name);
  }
  const size_t nc = names.size();
  std::vector<float> aux(n * nc);
  for (size_t i = 0; i < n; ++i) {
    float* p = &aux[i * nc];
    p[0] = f.depth_m[i];
    p[1] = f.normal[3 * i], p[2] = f.normal[3 * i + 1], p[3] = f.normal[3 * i + 2];
    p[4] = static_cast<float>(f.object_id[i]);  // exact below 2^24
    p[5] = f.motion_px_s[2 * i], p[6] = f.motion_px_s[2 * i + 1];
    if (with_samples) p[7] = static_cast<float>(f.samples[i]);  // exact below 2^24
    for (size_t m = 0; m < f.masks.size(); ++m) p[first_mask + m] = static_cast<float>(f.masks[m].second[i]);
  }
  // Three parts, so that `leosim events` reads the luminance without decompressing the other 13
  // channels (a tenth of the time); the colour part first, for viewers that show one part.
  writeImagePartsAtomically(path, {{"rgb", {f.width, f.height, 3, PixelType::kFloat, {"R", "G", "B"}, true}, f.rgb.data()},
                                   {"luminance", {f.width, f.height, 1, PixelType::kFloat, {"Y"}, true}, f.luminance.data()},
                                   {"aux", {f.width, f.height, static_cast<int>(nc), PixelType::kFloat, names, true}, aux.data()}});
}

Frame readFrameExr(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw InputError(path + ": cannot read EXR: " + OIIO::geterror());
  // Every channel of every part (one part in frames older than the three-part layout), found by
  // name: OpenEXR stores channels in its own order.
  const int width = in->spec().width, height = in->spec().height;
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  std::vector<std::pair<std::string, std::vector<float>>> channels;
  for (int part = 0; in->seek_subimage(part, 0); ++part) {
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width != width || spec.height != height) throw InputError(path + ": parts of different sizes");
    const auto nc = static_cast<size_t>(spec.nchannels);
    std::vector<float> pixels(n * nc);
    if (!in->read_image(part, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()))
      throw InputError(path + ": truncated or corrupt EXR: " + in->geterror());
    for (size_t c = 0; c < nc; ++c) {
      std::vector<float> plane(n);
      for (size_t i = 0; i < n; ++i) plane[i] = pixels[i * nc + c];
      channels.emplace_back(spec.channelnames[c], std::move(plane));
    }
  }
  auto channel = [&](const std::string& name) -> const std::vector<float>* {
    for (const auto& [have, plane] : channels)
      if (have == name) return &plane;
    return nullptr;
  };
  std::vector<const std::vector<float>*> p;
  for (const auto& name : kChannels) {
    p.push_back(channel(name));
    if (!p.back())
      throw InputError(path + ": expected a leosim frame with channels R G B Y depth.Z N.X N.Y N.Z objectId motion.U motion.V, missing " +
                       name);
  }
  Frame f(width, height);
  for (size_t i = 0; i < n; ++i) {
    for (size_t c = 0; c < 3; ++c) f.rgb[3 * i + c] = (*p[c])[i], f.normal[3 * i + c] = (*p[5 + c])[i];
    f.luminance[i] = (*p[3])[i], f.depth_m[i] = (*p[4])[i];
    f.object_id[i] = static_cast<std::uint32_t>((*p[8])[i]);
    f.motion_px_s[2 * i] = (*p[9])[i], f.motion_px_s[2 * i + 1] = (*p[10])[i];
  }
  for (const auto& [name, plane] : channels) {
    if (name == "spp") {
      f.samples.resize(n);
      for (size_t i = 0; i < n; ++i) f.samples[i] = static_cast<std::uint32_t>(std::max(0.0f, plane[i]));
    }
    if (name.rfind("mask.", 0) != 0) continue;
    std::vector<std::uint8_t> mask(n);
    for (size_t i = 0; i < n; ++i) mask[i] = plane[i] > 0.5f ? 1 : 0;
    f.masks.emplace_back(name.substr(5), std::move(mask));
  }
  return f;
}

void writePreviewPng(const std::string& path, const Frame& f, double white_cd_m2) {
  const size_t n = static_cast<size_t>(f.width) * static_cast<size_t>(f.height);
  std::vector<unsigned char> pixels(n * 3);
  for (size_t i = 0; i < 3 * n; ++i) {
    const double v = std::clamp(static_cast<double>(f.rgb[i]) / white_cd_m2, 0.0, 1.0);
    pixels[i] = static_cast<unsigned char>(std::lround(255.0 * linearToSrgb(v)));
  }
  writeImageAtomically(path, {f.width, f.height, 3, PixelType::kUint8, {}, false}, pixels.data());
}

}  // namespace leo::render
