#pragma once
// The scene's textures: image files read once through OpenImageIO into linear float RGB and looked up
// bilinearly with periodic wrap. sRGB-encoded integer images are decoded when loaded, so filtering
// happens on linear values (what reflectance is). Lookups are const and thread-safe.
#include <Eigen/Core>
#include <memory>
#include <string>

namespace leo::render {

class TextureLibrary {
 public:
  TextureLibrary();
  ~TextureLibrary();
  TextureLibrary(const TextureLibrary&) = delete;
  TextureLibrary& operator=(const TextureLibrary&) = delete;

  // Loads a file (once per path and encoding) and returns its id. srgb: decode 8/16-bit values from
  // sRGB (float files are always linear). Throws InputError naming the file when it cannot be read.
  int add(const std::string& path, bool srgb);
  // RGB at uv (origin top-left, v down, repeating); a grey image gives equal channels.
  Eigen::Vector3d lookup(int id, const Eigen::Vector2d& uv) const;
  int size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace leo::render
