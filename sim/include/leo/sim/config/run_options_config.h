#pragma once
// The `run:` keys (start_s, end_s, render_rate_hz, samples_per_pixel, max_depth, write_frames), read
// over whatever `options` already holds, then checked at their file:line. Scenarios and dataset
// sequences share it.
#include "leo/sim/config/config_reader.h"
#include "leo/sim/run/run_options.h"

namespace leo::sim {

void readRunOptions(ConfigReader& r, RunOptions& options);

}  // namespace leo::sim
