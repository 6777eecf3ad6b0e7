#pragma once
// Writing an image file (PNG, EXR, or anything OpenImageIO knows by the extension) atomically:
// OpenImageIO writes a temporary name beside the target, renamed into place when complete, so a
// killed process never leaves a truncated image behind. Shared by frames, APS frames and textures.
#include <filesystem>
#include <string>
#include <vector>

namespace leo {

enum class PixelType { kUint8, kUint16, kFloat };

struct ImageLayout {
  int width = 0, height = 0, channels = 0;
  PixelType type = PixelType::kFloat;
  std::vector<std::string> channel_names;  // empty: the format's defaults (R, G, B, ...)
  bool zip_compression = false;            // EXR
};

// pixels: width × height × channels values of `type`, interleaved, rows top to bottom. Creates the
// parent folder. Throws InputError naming the path when it cannot be written.
void writeImageAtomically(const std::filesystem::path& path, const ImageLayout& layout, const void* pixels);

// One part of a multi-part OpenEXR file: a reader loads one part without decompressing the others
// (OpenEXR compresses each part's scanline blocks on their own), so a consumer of one channel of a
// many-channel frame pays for that channel only.
struct ImagePart {
  std::string name;
  ImageLayout layout;
  const void* pixels = nullptr;
};
// All parts must have the same size; the first is what single-part readers and viewers show.
void writeImagePartsAtomically(const std::filesystem::path& path, const std::vector<ImagePart>& parts);

}  // namespace leo
