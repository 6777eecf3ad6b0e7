#pragma once
// The smallest dataset worth building in a test: three 40 ms sequences of the fly-around at one
// sample per pixel without adaptive sampling or the diffuse filter (a few hundred events each), one of them port-less with the printed checker.
#include <filesystem>
#include <string>

#include "temp_dir.h"

namespace leo::testing {

inline std::filesystem::path writeTinyDatasetConfig(const TempDir& dir) {
  const std::string scenario = std::string(LEOSIM_SOURCE_DIR) + "/configs/scenarios/fly_around.yaml";
  const std::string run =
      "render_rate_hz: 100, time_sampling: fixed, samples_per_pixel: 1, max_depth: 1, adaptive_sampling: {enabled: false}, diffuse_filter_radius_px: 0";
  return dir.write("dataset.yaml",
                   "dataset:\n  events_per_window: 200\n  sequences:\n"
                   "    - {name: early, scenario: " +
                       scenario + ", start_s: 1.0, end_s: 1.04, " + run +
                       "}\n"
                       "    - {name: late, scenario: " +
                       scenario + ", start_s: 3.0, end_s: 3.04, " + run +
                       "}\n"
                       "    - {name: portless, scenario: " +
                       scenario + ", start_s: 1.0, end_s: 1.04, port: false, augmentation: printed_checker, " + run + "}\n");
}

}  // namespace leo::testing
