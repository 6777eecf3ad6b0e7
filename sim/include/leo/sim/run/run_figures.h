#pragma once
// The figures of a finished run that studies and the CLI use, typed. They are read from the run's
// summary document (its own, or another shard's summary.json) here and only here, next to the
// writer (sim/src/run/run_finish.cpp), so that a renamed key is one change.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>

namespace leo::sim {

struct RunDetectionFigures {
  long windows = 0, visible_windows = 0, false_positives = 0;  // false positives: visible and not
  std::optional<double> rate_visible;                          // none without visible windows
  std::optional<double> centre_error_mean_px, centre_error_max_px;
};

struct RunSaturationFigures {
  long frames = 0;
  std::optional<double> roi_mean_percent, roi_max_percent;  // none when the mock-up is never in view
};

struct RunFigures {
  double simulated_s = 0.0;
  long frames = 0;
  std::size_t events = 0;
  double event_rate_hz = 0.0, noise_fraction = 0.0;
  double render_s = 0.0, sensor_s = 0.0, detect_s = 0.0;
  std::optional<RunDetectionFigures> detection;    // a run with a model
  std::optional<RunSaturationFigures> saturation;  // a run with the APS
};

// Throws InputError naming the key where the document lacks one (a summary.json edited by hand).
RunFigures runFigures(const nlohmann::json& summary);

}  // namespace leo::sim
