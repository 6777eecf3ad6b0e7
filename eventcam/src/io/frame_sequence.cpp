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

std::vector<float> readLuminanceFrame(const fs::path& file, int width, int height, double png_scale) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) throw InputError(file.string() + ": cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width != width || spec.height != height)
    throw InputError(fmt::format("{}: image is {} x {}, the sensor {} x {}", file.string(), spec.width, spec.height, width, height));
  std::vector<float> pixels(static_cast<size_t>(width) * height * static_cast<size_t>(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()))
    throw InputError(file.string() + ": truncated or corrupt image: " + in->geterror());
  // Integer formats come back normalised to [0, 1]: turn them back into counts, then cd/m².
  const bool integer = spec.format.basetype != OIIO::TypeDesc::FLOAT && spec.format.basetype != OIIO::TypeDesc::HALF;
  const double scale = integer ? png_scale * (std::pow(2.0, 8.0 * static_cast<double>(spec.format.size())) - 1.0) : 1.0;
  const auto& names = spec.channelnames;
  const auto y = std::find(names.begin(), names.end(), "Y");
  std::vector<float> lum(static_cast<size_t>(width) * height);
  const size_t nc = static_cast<size_t>(spec.nchannels);
  for (size_t i = 0; i < lum.size(); ++i) {
    const float* p = &pixels[i * nc];
    double v;
    if (y != names.end()) v = p[y - names.begin()];
    else if (nc >= 3) v = 0.2126 * static_cast<double>(p[0]) + 0.7152 * static_cast<double>(p[1]) + 0.0722 * static_cast<double>(p[2]);
    else v = p[0];
    lum[i] = static_cast<float>(v * scale);
  }
  return lum;
}

}  // namespace leo::eventcam
