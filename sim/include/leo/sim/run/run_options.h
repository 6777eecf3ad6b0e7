#pragma once
// How `leosim run` samples a scenario: the time window, when to render (render_schedule.h) and at
// what quality, what to write, and how often to checkpoint for resuming.
#include <string>
#include <vector>

#include "leo/render/path_tracer.h"
#include "leo/sim/run/render_schedule.h"

namespace leo::sim {

struct RunOptions {
  double start_s = 0.0;
  double end_s = -1.0;          // < 0: the trajectory's end
  TimeSamplingOptions sampling;
  int samples_per_pixel = 4;   // every pixel's count without adaptive sampling
  render::SamplerKind sampler = render::SamplerKind::kIndependent;
  render::LightSampling light_sampling = render::LightSampling::kPower;
  // Per-pixel adaptive sampling (render/path_tracer.h). Its log floor is left at 0 here to mean
  // "the DVS's dark illuminance seen through the lens", the level below which the sensor's log
  // response flattens and render noise cannot become events.
  render::AdaptiveSamplingOptions adaptive_sampling{false, 4, 64, 0.02, 0.0};
  int max_depth = 4;
  bool write_frames = false;    // frames/NNNNNN.exr
  std::vector<std::string> event_formats;  // besides events.h5: any of txt, npy, aedat4
  bool write_animation = true;  // plots/event_frames.avi
  double segment_s = 0.25;      // checkpoint interval (rounded to whole APS frames)
  int threads = 0;
  // Not config keys: what the command line (or a dataset, study or benchmark, for the runs it owns) says.
  bool force = false;              // --force: past the run-size bound (run_size.h)
  bool replace_other_run = false;  // --replace: remove a run of other settings in the folder, finished or not
  void check() const;
};

}  // namespace leo::sim
