#pragma once
// How `leosim run` samples a scenario: the time window, the render rate and quality.
namespace leo::sim {

struct RunOptions {
  double start_s = 0.0;
  double end_s = -1.0;          // < 0: the trajectory's end
  double render_rate_hz = 200.0;
  int samples_per_pixel = 4;
  int max_depth = 4;
  bool write_frames = false;    // frames/NNNNNN.exr
  int threads = 0;
  void check() const;
};

}  // namespace leo::sim
