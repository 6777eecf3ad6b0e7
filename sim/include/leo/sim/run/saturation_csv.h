#pragma once
// saturation.csv: one row per APS frame:
//   frame, t_start_s, t_end_s, saturated_percent, roi_saturated_percent, roi_pixels
// the region of interest being the mock-up (bus, port, ring, markers) as rendered at the end of the
// exposure. roi_saturated_percent is empty when the mock-up is out of view.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace leo::sim {

struct SaturationRow {
  std::uint64_t frame = 0;
  double t_start_s = 0.0, t_end_s = 0.0;
  double saturated_percent = 0.0;
  std::optional<double> roi_saturated_percent;  // over the mock-up (empty: out of view)
  std::uint64_t roi_pixels = 0;
  std::optional<double> ring_saturated_percent;  // over the navigational ring, what the detector needs (empty: out of view)
  std::uint64_t ring_pixels = 0;
};

// One column's mean and largest value over the frames where it is known; empty where none is.
struct SaturationSummary {
  double mean_percent = 0.0, max_percent = 0.0;
  std::size_t frames = 0;
};
std::optional<SaturationSummary> summariseSaturation(const std::vector<SaturationRow>& rows, std::optional<double> SaturationRow::*column);

void writeSaturationCsv(const std::filesystem::path& path, const std::vector<SaturationRow>& rows);
// Throws InputError naming file:line on malformed input.
std::vector<SaturationRow> readSaturationCsv(const std::filesystem::path& path);

}  // namespace leo::sim
