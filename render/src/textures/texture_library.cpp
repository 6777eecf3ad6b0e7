#include "leo/render/textures/texture_library.h"

#include <OpenImageIO/imagebuf.h>

#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "leo/core/error.h"
#include "leo/core/quiet_stderr.h"
#include "leo/render/color.h"

namespace leo::render {

struct TextureLibrary::Impl {
  std::vector<std::unique_ptr<OIIO::ImageBuf>> images;  // float, linear, 3 channels
  std::map<std::pair<std::string, bool>, int> ids;
};

TextureLibrary::TextureLibrary() : impl_(std::make_unique<Impl>()) {}
TextureLibrary::~TextureLibrary() = default;

int TextureLibrary::size() const { return static_cast<int>(impl_->images.size()); }

int TextureLibrary::add(const std::string& path, bool srgb) {
  const auto key = std::make_pair(path, srgb);
  if (auto it = impl_->ids.find(key); it != impl_->ids.end()) return it->second;
  OIIO::ImageBuf file(path);
  bool read = false;
  {
    const QuietStderr quiet;  // libpng's own line about a broken file; ours follows
    read = file.read(0, 0, true, OIIO::TypeDesc::FLOAT);
  }
  if (!read) {
    std::string why = file.geterror();
    for (char& c : why)
      if (c == '\n') c = ' ';
    throw InputError(path + ": cannot read texture (" + (why.empty() ? "unreadable" : why) + ")");
  }
  const OIIO::ImageSpec& spec = file.spec();
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1) throw InputError(path + ": texture has no pixels");
  const bool decode = srgb && !file.nativespec().format.is_floating_point();  // read() made the buffer float
  OIIO::ImageSpec linear_spec(spec.width, spec.height, 3, OIIO::TypeDesc::FLOAT);
  auto image = std::make_unique<OIIO::ImageBuf>(linear_spec);
  std::vector<float> in(static_cast<size_t>(spec.nchannels));
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      file.getpixel(x + spec.x, y + spec.y, in.data(), spec.nchannels);
      float rgb[3];
      for (int c = 0; c < 3; ++c) {
        // Grey (and grey + alpha) images give every channel their first one.
        const double v = in[static_cast<size_t>(spec.nchannels >= 3 ? c : 0)];
        rgb[c] = static_cast<float>(decode ? srgbToLinear(v) : v);
      }
      image->setpixel(x, y, rgb, 3);
    }
  impl_->images.push_back(std::move(image));
  const int id = static_cast<int>(impl_->images.size() - 1);
  impl_->ids.emplace(key, id);
  return id;
}

Eigen::Vector3d TextureLibrary::lookup(int id, const Eigen::Vector2d& uv) const {
  float rgb[3];
  impl_->images[static_cast<size_t>(id)]->interppixel_NDC(
      static_cast<float>(uv.x() - std::floor(uv.x())), static_cast<float>(uv.y() - std::floor(uv.y())), rgb, OIIO::ImageBuf::WrapPeriodic);
  return {rgb[0], rgb[1], rgb[2]};
}

}  // namespace leo::render
