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

  template <class Archive>
  void visit(Archive& a) {
    a("enabled", enabled, "the temporal filter over the windows' poses");
    a("gate_position_m", gate_position_m, "a detection farther from the predicted centre is not taken");
    a("max_coast_windows", max_coast_windows, "windows predicted without a detection before the track is dropped");
    a("position_gain", position_gain, "alpha of the constant-velocity alpha-beta filter");
    a("velocity_gain", velocity_gain, "beta of the constant-velocity alpha-beta filter");
    a("normal_gain", normal_gain, "the ring normal's share of each detection");
    a("roll_gain", roll_gain, "the roll's share of each detection");
  }
};

}  // namespace leo::detect
