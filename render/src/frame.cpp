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
    : width(w), height(h), rgb(static_cast<size_t>(w) * static_cast<size_t>(h) * 3, 0.0f), luminance(static_cast<size_t>(w) * static_cast<size_t>(h), 0.0f),
      depth_m(luminance.size(), 0.0f), normal(rgb.size(), 0.0f), object_id(luminance.size(), 0), motion_px_s(2 * luminance.size(), 0.0f) {}

double meanSamplesPerPixel(const std::vector<std::uint32_t>& samples) {
  double sum = 0.0;
  for (std::uint32_t n : samples) sum += n;
  return samples.empty() ? 0.0 : sum / static_cast<double>(samples.size());
}

void writeFrameExr(const std::string& path, const Frame& f) {
  const size_t n = static_cast<size_t>(f.width) * static_cast<size_t>(f.height);
  std::vector<std::string> names = kChannels;
  const bool with_samples = f.samples.size() == n;
  if (with_samples) names.push_back("spp");
  const size_t first_mask = names.size();
  for (const auto& [name, mask] : f.masks) {
    if (mask.size() != n) throw std::invalid_argument("mask '" + name + "' does not match the frame size");
    names.push_back("mask." + name);
  }
  const size_t nc = names.size();
  std::vector<float> pixels(n * nc);
  for (size_t i = 0; i < n; ++i) {
    float* p = &pixels[i * nc];
    p[0] = f.rgb[3 * i], p[1] = f.rgb[3 * i + 1], p[2] = f.rgb[3 * i + 2], p[3] = f.luminance[i], p[4] = f.depth_m[i];
    p[5] = f.normal[3 * i], p[6] = f.normal[3 * i + 1], p[7] = f.normal[3 * i + 2];
    p[8] = static_cast<float>(f.object_id[i]);  // exact below 2^24
    p[9] = f.motion_px_s[2 * i], p[10] = f.motion_px_s[2 * i + 1];
    if (with_samples) p[kChannels.size()] = static_cast<float>(f.samples[i]);  // exact below 2^24
    for (size_t m = 0; m < f.masks.size(); ++m) p[first_mask + m] = static_cast<float>(f.masks[m].second[i]);
  }
  writeImageAtomically(path, {f.width, f.height, static_cast<int>(nc), PixelType::kFloat, names, true}, pixels.data());
}

Frame readFrameExr(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw InputError(path + ": cannot read EXR: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  // OpenEXR stores channels in its own order: find ours by name.
  std::vector<size_t> where;
  for (const auto& name : kChannels) {
    const auto it = std::find(spec.channelnames.begin(), spec.channelnames.end(), name);
    if (it == spec.channelnames.end())
      throw InputError(path + ": expected a leosim frame with channels R G B Y depth.Z N.X N.Y N.Z objectId motion.U motion.V, missing " + name);
    where.push_back(static_cast<size_t>(it - spec.channelnames.begin()));
  }
  Frame f(spec.width, spec.height);
  const size_t n = static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height), nc = static_cast<size_t>(spec.nchannels);
  std::vector<float> pixels(n * nc);
  if (!in->read_image(0, 0, 0, static_cast<int>(nc), OIIO::TypeDesc::FLOAT, pixels.data()))
    throw InputError(path + ": truncated or corrupt EXR: " + in->geterror());
  for (size_t i = 0; i < n; ++i) {
    float p[11];
    for (size_t c = 0; c < 11; ++c) p[c] = pixels[i * nc + where[c]];
    f.rgb[3 * i] = p[0], f.rgb[3 * i + 1] = p[1], f.rgb[3 * i + 2] = p[2], f.luminance[i] = p[3], f.depth_m[i] = p[4];
    f.normal[3 * i] = p[5], f.normal[3 * i + 1] = p[6], f.normal[3 * i + 2] = p[7];
    f.object_id[i] = static_cast<std::uint32_t>(p[8]);
    f.motion_px_s[2 * i] = p[9], f.motion_px_s[2 * i + 1] = p[10];
  }
  for (size_t c = 0; c < spec.channelnames.size(); ++c) {
    const std::string& name = spec.channelnames[c];
    if (name == "spp") {
      f.samples.resize(n);
      for (size_t i = 0; i < n; ++i) f.samples[i] = static_cast<std::uint32_t>(std::max(0.0f, pixels[i * nc + c]));
    }
    if (name.rfind("mask.", 0) != 0) continue;
    std::vector<std::uint8_t> mask(n);
    for (size_t i = 0; i < n; ++i) mask[i] = pixels[i * nc + c] > 0.5f ? 1 : 0;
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
