#pragma once
// A joint-space trajectory through waypoints: quintic Hermite segments with velocities chosen at
// interior waypoints (zero at the ends, at pauses and where a joint reverses) and zero acceleration
// at every waypoint, so position, velocity and acceleration are all continuous. Segment times are
// given or derived from the joint limits; the whole trajectory is then checked against the limits.
#include <optional>
#include <string>
#include <vector>

#include "leo/sim/robot/ur5e.h"

namespace leo::sim {

struct JointWaypoint {
  Joints q = Joints::Zero();
  std::optional<double> time_s;  // absolute arrival time; derived from the limits when absent
  double pause_s = 0.0;          // hold here this long after arriving
  std::string label;             // where it came from, for errors: "waypoints[3]"
};

struct TrajectoryTiming {
  // Derived segments run at this fraction of the joint speed limit (and its square of the
  // acceleration limit, since a time-scaled move scales acceleration quadratically).
  double speed_fraction = 0.5;
  double min_segment_s = 0.05;
  void check() const;
  template <class Archive>
  void visit(Archive& a) {  // min_segment_s is the planner's, not a key
    a("speed_fraction", speed_fraction, "derived segment times run at this fraction of the joint speed limit");
  }
};

class JointTrajectory {
 public:
  // Throws OptionError naming the waypoint's label when times do not increase or a limit is broken.
  static JointTrajectory fromWaypoints(const std::vector<JointWaypoint>& waypoints, const Ur5eLimits& limits,
                                       const TrajectoryTiming& timing = {});

  // Through recorded samples (every one timed): the same quintic segments, each sample's velocity
  // estimated from its neighbours (three-point, for uneven spacing; one-sided at the ends), so the
  // motion between samples is smooth and passes every sample exactly. Only the position limit is
  // checked: the robot kept its own speed and acceleration limits, and a derivative of measured
  // joints would fail them on the measurement's noise alone.
  static JointTrajectory throughSamples(const std::vector<JointWaypoint>& samples, const Ur5eLimits& limits);

  double startTime() const { return segments_.empty() ? hold_time_ : segments_.front().t0; }
  double endTime() const { return segments_.empty() ? hold_time_ : segments_.back().t1; }
  double duration() const { return endTime() - startTime(); }
  // Before the start and after the end the robot holds still at the first / last waypoint.
  Joints position(double t_s) const;
  Joints velocity(double t_s) const;
  Joints acceleration(double t_s) const;
  // Arrival times of the waypoints (after pauses are inserted, a paused waypoint appears twice).
  std::vector<double> knotTimes() const;

 private:
  struct Segment {
    double t0, t1;
    Joints q0, q1, v0, v1;
  };
  const Segment* segmentAt(double t_s, double& s) const;
  std::vector<Segment> segments_;
  Joints hold_q_ = Joints::Zero();
  double hold_time_ = 0.0;
};

}  // namespace leo::sim
