#pragma once
// A rendered frame: linear RGB radiance in photometric units (its luminance Y is in cd/m²) and AOVs.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace leo::render {

struct Frame {
  int width = 0, height = 0;
  std::vector<float> rgb;                // 3 per pixel, row-major; 32-bit: glints reach 1e9 cd/m²
  std::vector<float> luminance;          // cd/m²
  std::vector<float> depth_m;            // camera-frame z of the first hit through the pixel centre; 0 = none
  std::vector<float> normal;             // 3 per pixel, world frame, of the first hit
  std::vector<std::uint32_t> object_id;  // of the first hit; 0 = background
  std::vector<float> motion_px_s;        // 2 per pixel: screen-space velocity of the first hit (0 without motion)
  std::vector<std::uint32_t> samples;    // paths averaged per pixel (adaptive sampling varies it); empty: unknown
  // Named 0/1 masks (ring, markers, ...), made by whoever knows what the object ids mean.
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> masks;
  std::uint64_t rays_traced = 0;  // every ray cast: camera, bounce and shadow rays, AOV rays

  Frame() = default;
  Frame(int w, int h);
  size_t index(int x, int y) const { return static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x); }
};

// The mean of a frame's per-pixel sample counts (0 when they are unknown).
double meanSamplesPerPixel(const std::vector<std::uint32_t>& samples);

// 32-bit float, ZIP-compressed, three-part OpenEXR: "rgb" (R, G, B), "luminance" (Y) and "aux": depth.Z,
// N.X, N.Y, N.Z, objectId (as float), motion.U, motion.V (px/s), spp (samples per pixel, when known)
// and one mask.NAME per mask. readFrameExr also reads the older one-part frames.
void writeFrameExr(const std::string& path, const Frame& frame);
Frame readFrameExr(const std::string& path);  // throws InputError for missing or malformed files
// An 8-bit preview: luminance scaled so that `white_cd_m2` maps to 1, then sRGB-encoded.
void writePreviewPng(const std::string& path, const Frame& frame, double white_cd_m2);

}  // namespace leo::render
