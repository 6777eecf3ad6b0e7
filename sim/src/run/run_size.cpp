#include "leo/sim/run/run_size.h"

#include <fmt/format.h>

#include <algorithm>

#include "leo/core/error.h"

namespace leo::sim {

RunSize estimateRunSize(const Scenario& s, const RunOptions& o) {
  RunSize size;
  size.start_s = o.start_s;
  size.end_s = o.end_s >= 0.0 ? o.end_s : s.endTime();
  size.max_rate_hz = o.sampling.adaptive ? o.sampling.max_rate_hz : o.sampling.rate_hz;
  if (s.aps_enabled)
    size.max_rate_hz += s.aps.frame_rate_hz * std::max(1, s.aps.sub_frames_per_exposure);  // each exposure forces its sub-frames
  size.max_frames = std::max(0.0, size.end_s - size.start_s) * size.max_rate_hz + 1.0;
  return size;
}

void checkRunSize(const Scenario& s, const RunOptions& o) {
  const RunSize size = estimateRunSize(s, o);
  if (o.force || size.max_frames <= kMaxRunFramesWithoutForce) return;
  throw InputError(fmt::format(
      "{}: needs --force: the run from {:g} s to {:g} s renders up to {:.3g} frames (at up to {:g} frames/s), more than the {:g} "
      "a run renders without it; pass --force if that is meant",
      s.source_file.string(), size.start_s, size.end_s, size.max_frames, size.max_rate_hz, kMaxRunFramesWithoutForce));
}

}  // namespace leo::sim
