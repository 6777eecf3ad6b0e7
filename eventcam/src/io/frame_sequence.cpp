#include "leo/eventcam/io/frame_sequence.h"

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "leo/core/error.h"

namespace leo::eventcam {
namespace fs = std::filesystem;

std::vector<FrameEntry> readFrameIndex(const fs::path& dir) {
  const fs::path index = dir / "timestamps.csv";
  std::ifstream in(index);
  if (!in) throw InputError(index.string() + ": cannot open (a frames folder needs timestamps.csv with 'file,t_s' rows)");
  std::string line;
  std::getline(in, line);
  if (line != "file,t_s") throw InputError(index.string() + ":1: expected the header 'file,t_s', got '" + line + "'");
  std::vector<FrameEntry> frames;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (line.empty()) continue;
    const auto comma = line.find(',');
    char* end = nullptr;
    const double t = comma == std::string::npos ? 0.0 : std::strtod(line.c_str() + comma + 1, &end);
    if (comma == std::string::npos || comma == 0 || !end || *end != '\0' || end == line.c_str() + comma + 1)
      throw InputError(fmt::format("{}:{}: expected 'file,t_s', got '{}'", index.string(), line_no, line));
    if (!frames.empty() && !(t > frames.back().t_s))
      throw InputError(fmt::format("{}:{}: t_s {} is not after the previous frame's {}", index.string(), line_no, t, frames.back().t_s));
    frames.push_back({dir / line.substr(0, comma), t});
  }
  if (frames.size() < 2) throw InputError(index.string() + ": expected at least 2 frames");
  return frames;
}

namespace {

// The image's pixels as floats in cd/m² (integer formats scaled back to counts, then by png_scale),
// with its channel names.
struct LoadedImage {
  std::vector<float> pixels;
  std::vector<std::string> names;
  size_t channels = 0;
};

LoadedImage loadImage(const fs::path& file, int width, int height, double png_scale) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) throw InputError(file.string() + ": cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width != width || spec.height != height)
    throw InputError(fmt::format("{}: image is {} x {}, the sensor {} x {}", file.string(), spec.width, spec.height, width, height));
  LoadedImage img;
  img.channels = static_cast<size_t>(spec.nchannels);
  img.names = spec.channelnames;
  img.pixels.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * img.channels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.pixels.data()))
    throw InputError(file.string() + ": truncated or corrupt image: " + in->geterror());
  // Integer formats come back normalised to [0, 1]: turn them back into counts, then cd/m².
  const bool integer = spec.format.basetype != OIIO::TypeDesc::FLOAT && spec.format.basetype != OIIO::TypeDesc::HALF;
  const double scale = integer ? png_scale * (std::pow(2.0, 8.0 * static_cast<double>(spec.format.size())) - 1.0) : 1.0;
  if (scale != 1.0)
    for (auto& v : img.pixels) v = static_cast<float>(static_cast<double>(v) * scale);
  return img;
}

std::ptrdiff_t channelIndex(const LoadedImage& img, const char* name) {
  const auto it = std::find(img.names.begin(), img.names.end(), name);
  return it == img.names.end() ? -1 : it - img.names.begin();
}

}  // namespace

std::vector<float> readLuminanceFrame(const fs::path& file, int width, int height, double png_scale) {
  const LoadedImage img = loadImage(file, width, height, png_scale);
  const std::ptrdiff_t y = channelIndex(img, "Y");
  std::vector<float> lum(static_cast<size_t>(width) * static_cast<size_t>(height));
  for (size_t i = 0; i < lum.size(); ++i) {
    const float* p = &img.pixels[i * img.channels];
    double v;
    if (y >= 0) v = static_cast<double>(p[y]);
    else if (img.channels >= 3) v = 0.2126 * static_cast<double>(p[0]) + 0.7152 * static_cast<double>(p[1]) + 0.0722 * static_cast<double>(p[2]);
    else v = static_cast<double>(p[0]);
    lum[i] = static_cast<float>(v);
  }
  return lum;
}

std::vector<float> readColourFrame(const fs::path& file, int width, int height, double png_scale) {
  const LoadedImage img = loadImage(file, width, height, png_scale);
  const std::ptrdiff_t r = channelIndex(img, "R"), g = channelIndex(img, "G"), b = channelIndex(img, "B");
  const bool named = r >= 0 && g >= 0 && b >= 0;
  if (!named && img.channels != 1 && img.channels < 3 && channelIndex(img, "Y") < 0)
    throw InputError(fmt::format("{}: expected R G B, Y or one channel, got {} channels", file.string(), img.channels));
  const std::ptrdiff_t y = std::max<std::ptrdiff_t>(0, channelIndex(img, "Y"));
  std::vector<float> rgb(static_cast<size_t>(width) * static_cast<size_t>(height) * 3);
  for (size_t i = 0; i < rgb.size() / 3; ++i) {
    const float* p = &img.pixels[i * img.channels];
    for (size_t c = 0; c < 3; ++c)
      rgb[3 * i + c] = named ? p[c == 0 ? r : c == 1 ? g : b] : img.channels >= 3 ? p[c] : p[y];
  }
  return rgb;
}

}  // namespace leo::eventcam
