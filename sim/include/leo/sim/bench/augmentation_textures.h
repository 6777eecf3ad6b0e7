#pragma once
// The "physical augmentation" panels' images (seed paper: patterns stuck around the port or in
// place of the foil so the detector does not learn the Mylar alone), generated from a seed so the
// committed PNGs can be remade byte for byte. Materials that use them are described in the bench
// scene (mockup.augmentation.panels); the images only hold the patterns.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace leo::sim {

struct TextureImage {
  std::string name;  // file stem: <name>.png
  int width = 0, height = 0, channels = 3;
  std::vector<float> values;  // interleaved, [0, 1]: linear reflectance, or a tangent-space normal as (n + 1) / 2
  bool srgb = true;           // albedo: stored sRGB-encoded; normal maps are stored linear
};

// printed_checker, white_paint, kapton_tape, fabric (+ fabric_normal), gold_foil_normal, noise.
std::vector<TextureImage> makeAugmentationTextures(std::uint64_t seed, int size_px = 256);

// 8-bit PNG, written atomically; the same image gives the same bytes.
void writeTexturePng(const std::filesystem::path& path, const TextureImage& image);

}  // namespace leo::sim
