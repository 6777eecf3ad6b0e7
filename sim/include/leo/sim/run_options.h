#pragma once
// How `leosim run` samples a scenario: the time window, when to render (render_schedule.h) and at
// what quality, what to write, and how often to checkpoint for resuming.
#include <string>
#include <vector>

#include "leo/sim/render_schedule.h"

namespace leo::sim {

struct RunOptions {
  double start_s = 0.0;
  double end_s = -1.0;          // < 0: the trajectory's end
  TimeSamplingOptions sampling;
  int samples_per_pixel = 4;
  int max_depth = 4;
  bool write_frames = false;    // frames/NNNNNN.exr
  std::vector<std::string> event_formats;  // besides events.h5: any of txt, npy, aedat4
  bool write_animation = true;  // plots/event_frames.avi
  double segment_s = 0.25;      // checkpoint interval (rounded to whole APS frames)
  int threads = 0;
  void check() const;
};

}  // namespace leo::sim
