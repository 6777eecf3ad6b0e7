#include "leo/core/image_file.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>

#include "leo/core/atomic_file.h"
#include "leo/core/error.h"

namespace leo {

void writeImageAtomically(const std::filesystem::path& path, const ImageLayout& layout, const void* pixels) {
  const OIIO::TypeDesc type = layout.type == PixelType::kUint8 ? OIIO::TypeDesc::UINT8 : layout.type == PixelType::kUint16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::FLOAT;
  OIIO::ImageSpec spec(layout.width, layout.height, layout.channels, type);
  if (!layout.channel_names.empty()) spec.channelnames = layout.channel_names;
  if (layout.zip_compression) spec.attribute("compression", "zip");
  // The temporary name has no image extension, so the format is chosen from the target's.
  std::string extension = path.extension().string();
  if (!extension.empty()) extension.erase(0, 1);
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == "exr") extension = "openexr";
  const std::filesystem::path tmp = temporaryPathFor(path);
  if (!path.parent_path().empty()) std::filesystem::create_directories(path.parent_path());
  auto out = OIIO::ImageOutput::create(extension);
  if (!out || !out->open(tmp.string(), spec) || !out->write_image(type, pixels) || !out->close()) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw InputError(path.string() + ": cannot write image: " + (out ? out->geterror() : OIIO::geterror()));
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace leo
