#pragma once
// A folder of luminance frames for standalone use (like v2e): DIR/timestamps.csv with a header
// "file,t_s" and one row per frame, naming EXR files (channel Y, or R G B turned into luminance,
// in cd/m²) or 16-bit PNGs (counts × png_cd_m2_per_count).
#include <filesystem>
#include <string>
#include <vector>

namespace leo::eventcam {

struct FrameEntry {
  std::filesystem::path file;
  double t_s = 0.0;
};

// Throws InputError naming timestamps.csv:line for malformed rows and times that do not increase.
std::vector<FrameEntry> readFrameIndex(const std::filesystem::path& dir);
// Luminance in cd/m², width × height; throws InputError for unreadable files or a size mismatch.
std::vector<float> readLuminanceFrame(const std::filesystem::path& file, int width, int height, double png_cd_m2_per_count);
// Linear RGB in photometric units (3 per pixel), for colour APS frames; a one-channel (or Y-only)
// image gives R = G = B = its luminance.
std::vector<float> readColourFrame(const std::filesystem::path& file, int width, int height, double png_cd_m2_per_count);

}  // namespace leo::eventcam
