#include "leo/core/image_file.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>

#include "leo/core/atomic_file.h"
#include "leo/core/error.h"

namespace leo {

namespace {

OIIO::TypeDesc typeOf(PixelType t) {
  return t == PixelType::kUint8 ? OIIO::TypeDesc::UINT8 : t == PixelType::kUint16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::FLOAT;
}

OIIO::ImageSpec specOf(const ImageLayout& layout) {
  OIIO::ImageSpec spec(layout.width, layout.height, layout.channels, typeOf(layout.type));
  if (!layout.channel_names.empty()) spec.channelnames = layout.channel_names;
  if (layout.zip_compression) spec.attribute("compression", "zip");
  // OpenImageIO stamps EXR files with the time of writing unless told otherwise (empty: none), so
  // that two identical runs would differ in every frame; the manifest records when a run ran.
  spec.attribute("DateTime", "");
  return spec;
}

// The temporary name has no image extension, so the format is chosen from the target's.
std::string formatFor(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  if (!extension.empty()) extension.erase(0, 1);
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == "exr" ? "openexr" : extension;
}

// Runs write(out, tmp) on a temporary beside path and renames it into place; removes it on failure.
template <class Write>
void writeAtomically(const std::filesystem::path& path, Write write) {
  const std::filesystem::path tmp = temporaryPathFor(path);
  if (!path.parent_path().empty()) std::filesystem::create_directories(path.parent_path());
  auto out = OIIO::ImageOutput::create(formatFor(path));
  if (!out || !write(*out, tmp.string()) || !out->close()) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw InputError(path.string() + ": cannot write image: " + (out ? out->geterror() : OIIO::geterror()));
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

void writeImageAtomically(const std::filesystem::path& path, const ImageLayout& layout, const void* pixels) {
  writeAtomically(path, [&](OIIO::ImageOutput& out, const std::string& tmp) {
    return out.open(tmp, specOf(layout)) && out.write_image(typeOf(layout.type), pixels);
  });
}

void writeImagePartsAtomically(const std::filesystem::path& path, const std::vector<ImagePart>& parts) {
  std::vector<OIIO::ImageSpec> specs;
  for (const ImagePart& part : parts) {
    specs.push_back(specOf(part.layout));
    specs.back().attribute("oiio:subimagename", part.name);
  }
  writeAtomically(path, [&](OIIO::ImageOutput& out, const std::string& tmp) {
    if (!out.supports("multiimage") && parts.size() > 1) return false;
    if (!out.open(tmp, static_cast<int>(specs.size()), specs.data())) return false;
    for (size_t k = 0; k < parts.size(); ++k) {
      if (k > 0 && !out.open(tmp, specs[k], OIIO::ImageOutput::AppendSubimage)) return false;
      if (!out.write_image(typeOf(parts[k].layout.type), parts[k].pixels)) return false;
    }
    return true;
  });
}

}  // namespace leo
