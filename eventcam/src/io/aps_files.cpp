#include "leo/eventcam/io/aps_files.h"

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <algorithm>

#include "leo/core/image_file.h"
#include "leo/core/error.h"

namespace leo::eventcam {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> colourNames(int channels) {
  return channels == 3 ? std::vector<std::string>{"R", "G", "B"} : std::vector<std::string>{"Y"};
}

// OpenImageIO writes files itself, so the atomic write goes through core's temporary name with the
// format named explicitly (that name has no image extension).
std::unique_ptr<OIIO::ImageInput> openImage(const fs::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw InputError(path.string() + ": cannot read APS frame: " + OIIO::geterror());
  return in;
}

}  // namespace

void writeApsPng(const fs::path& path, const ApsFrame& frame, int adc_bits) {
  const int shift = 16 - adc_bits;
  std::vector<std::uint16_t> v(frame.dn.size());
  std::transform(frame.dn.begin(), frame.dn.end(), v.begin(), [shift](std::uint16_t d) { return static_cast<std::uint16_t>(d << shift); });
  writeImageAtomically(path, {frame.width, frame.height, frame.channels, PixelType::kUint16, {}, false}, v.data());
}

ApsFrame readApsPng(const fs::path& path, int adc_bits) {
  auto in = openImage(path);
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.format != OIIO::TypeDesc::UINT16 || (spec.nchannels != 1 && spec.nchannels != 3))
    throw InputError(fmt::format("{}: expected a 16-bit PNG with 1 or 3 channels, got {} channels of {}", path.string(), spec.nchannels,
                                 spec.format.c_str()));
  ApsFrame f;
  f.width = spec.width;
  f.height = spec.height;
  f.channels = spec.nchannels;
  f.dn.resize(static_cast<size_t>(f.width) * static_cast<size_t>(f.height) * static_cast<size_t>(f.channels));
  if (!in->read_image(0, 0, 0, f.channels, OIIO::TypeDesc::UINT16, f.dn.data()))
    throw InputError(path.string() + ": truncated or corrupt APS frame: " + in->geterror());
  for (auto& d : f.dn) d = static_cast<std::uint16_t>(d >> (16 - adc_bits));
  return f;
}

void writeApsExr(const fs::path& path, const ApsFrame& frame) {
  const int nc = frame.channels + 1;
  std::vector<std::string> names = colourNames(frame.channels);
  names.push_back("saturated");
  const size_t n = frame.saturated.size(), c = static_cast<size_t>(frame.channels);
  std::vector<float> px(n * static_cast<size_t>(nc));
  for (size_t i = 0; i < n; ++i) {
    for (size_t k = 0; k < c; ++k) px[i * (c + 1) + k] = static_cast<float>(frame.dn[i * c + k]);
    px[i * (c + 1) + c] = static_cast<float>(frame.saturated[i]);
  }
  writeImageAtomically(path, {frame.width, frame.height, nc, PixelType::kFloat, names, true}, px.data());
}

ApsFrame readApsExr(const fs::path& path) {
  auto in = openImage(path);
  const OIIO::ImageSpec& spec = in->spec();
  const auto& names = spec.channelnames;
  const int channels = std::find(names.begin(), names.end(), "R") != names.end() ? 3 : 1;
  std::vector<size_t> where;
  for (const auto& name : [&] {
         auto v = colourNames(channels);
         v.push_back("saturated");
         return v;
       }()) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw InputError(path.string() + ": not a leosim APS frame (missing channel " + name + ")");
    where.push_back(static_cast<size_t>(it - names.begin()));
  }
  ApsFrame f;
  f.width = spec.width;
  f.height = spec.height;
  f.channels = channels;
  const size_t n = static_cast<size_t>(f.width) * static_cast<size_t>(f.height), nc = static_cast<size_t>(spec.nchannels);
  std::vector<float> px(n * nc);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()))
    throw InputError(path.string() + ": truncated or corrupt APS frame: " + in->geterror());
  f.dn.resize(n * static_cast<size_t>(channels));
  f.saturated.resize(n);
  for (size_t i = 0; i < n; ++i) {
    for (size_t k = 0; k < static_cast<size_t>(channels); ++k)
      f.dn[i * static_cast<size_t>(channels) + k] = static_cast<std::uint16_t>(px[i * nc + where[k]]);
    f.saturated[i] = px[i * nc + where.back()] > 0.5f ? 1 : 0;
  }
  return f;
}

}  // namespace leo::eventcam
