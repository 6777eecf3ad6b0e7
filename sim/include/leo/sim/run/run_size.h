#pragma once
// How much work a run asks for, known before it starts: a slip of a key (`end_s: 1e9`) is refused up
// front, with the figure, instead of ending in bad_alloc after hours or taking the machine's memory.
#include "leo/sim/run/run_options.h"
#include "leo/sim/config/scenario.h"

namespace leo::sim {

// Most frames a run renders without --force: at the default quality a day of rendering on 2 cores.
constexpr double kMaxRunFramesWithoutForce = 100'000;

struct RunSize {
  double start_s = 0.0, end_s = 0.0;
  double max_frames = 0.0;  // at the fixed rate, or the adaptive maximum, plus the first
  double max_rate_hz = 0.0;
};

RunSize estimateRunSize(const Scenario& s, const RunOptions& o);

// Throws InputError naming the scenario file when the run passes the bound and o.force is false.
void checkRunSize(const Scenario& s, const RunOptions& o);

}  // namespace leo::sim
