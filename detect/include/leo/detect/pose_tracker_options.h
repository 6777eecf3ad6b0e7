#pragma once
// The temporal filter's settings (pose_tracker.h), apart so the pipeline's options can hold them.

namespace leo::detect {

struct PoseTrackerOptions {
  bool enabled = true;
  // A detection whose centre is farther than this from the prediction is not taken; after
  // max_coast_windows windows with nothing taken the track is dropped.
  double gate_position_m = 0.12;
  int max_coast_windows = 3;
  double position_gain = 0.6, velocity_gain = 0.3, normal_gain = 0.5, roll_gain = 0.5;
  void check() const;  // OptionError naming the field
};

}  // namespace leo::detect
