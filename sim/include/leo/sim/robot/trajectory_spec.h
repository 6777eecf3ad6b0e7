#pragma once
// A trajectory as the user describes it: waypoints given as joint angles or as poses of the ring or
// the mock-up in the camera or world frame, or made by one of the bench's sequence generators.
// buildTrajectory turns it into a JointTrajectory through the bench's inverse kinematics.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "leo/sim/bench/bench_geometry.h"
#include "leo/sim/robot/joint_trajectory.h"

namespace leo::sim {

struct PoseTarget {
  enum class Frame { kCamera, kWorld };
  enum class Body { kRing, kMockup };
  Frame frame = Frame::kCamera;
  Body body = Body::kRing;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // frame_from_body
};

struct TrajectoryWaypointSpec {
  std::optional<Joints> joints;  // exactly one of joints / pose
  std::optional<PoseTarget> pose;
  std::optional<double> time_s;
  double pause_s = 0.0;
  std::string label;  // "waypoints[2]", or "approach" for generated ones
};

struct TrajectorySpec {
  std::vector<TrajectoryWaypointSpec> waypoints;
  TrajectoryTiming timing;
};

// Throws OptionError(label, ...) for an unreachable pose or a broken limit.
JointTrajectory buildTrajectory(const TrajectorySpec& spec, const BenchGeometry& bench);

// ---- Generators for the sequences the bench records (all poses of the ring in the camera frame) ----

// The ring facing the camera squarely: ring z towards the camera, ring x along camera x.
Eigen::Matrix3d ringFacingCamera();
// Ring at `centre_cam`, turned by yaw (about camera y) and tilt (about camera x) from facing.
Eigen::Isometry3d ringPoseInCamera(const Eigen::Vector3d& centre_cam, double yaw_rad, double tilt_rad);

struct ApproachOptions {  // along the camera axis from far to near
  double from_range_m = 1.0, to_range_m = 0.45, duration_s = 8.0;
  double yaw_deg = 15.0, tilt_deg = 10.0;
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();  // lateral (camera x, y)
  int steps = 12;
  void check() const;
  template <class Archive>
  void visit(Archive& a) {
    a("from_range_m", from_range_m, "range of the ring centre at the start");
    a("to_range_m", to_range_m, "... and at the end");
    a("duration_s", duration_s, "");
    a("yaw_deg", yaw_deg, "about camera y");
    a("tilt_deg", tilt_deg, "about camera x");
    a("offset_m", offset_m, "lateral offset along camera x, y");
    a("steps", steps, "waypoints along the way");
  }
};
struct FlyAroundOptions {  // orbit the port at constant range (camera's view of a circling chaser)
  double range_m = 0.6, from_deg = -45.0, to_deg = 45.0, tilt_deg = 5.0, duration_s = 10.0;
  int steps = 16;
  void check() const;
  template <class Archive>
  void visit(Archive& a) {
    a("range_m", range_m, "constant range of the ring centre");
    a("from_deg", from_deg, "orbit angle at the start (yaw about camera y)");
    a("to_deg", to_deg, "... and at the end");
    a("tilt_deg", tilt_deg, "about camera x");
    a("duration_s", duration_s, "");
    a("steps", steps, "waypoints along the way");
  }
};
struct TiltSweepOptions {  // tilt about the camera's horizontal axis from -amplitude to +amplitude and back
  double range_m = 0.6, amplitude_deg = 35.0, cycles = 1.0, yaw_deg = 0.0, duration_s = 8.0;
  int steps = 24;
  void check() const;
  template <class Archive>
  void visit(Archive& a) {
    a("range_m", range_m, "range of the ring centre");
    a("amplitude_deg", amplitude_deg, "tilt from -amplitude to +amplitude and back");
    a("cycles", cycles, "how many times");
    a("yaw_deg", yaw_deg, "about camera y");
    a("duration_s", duration_s, "");
    a("steps", steps, "waypoints along the way");
  }
};
struct SlowDriftOptions {  // the paper's hard case: 1.5 mm/s
  double range_m = 0.6, speed_m_s = 0.0015, duration_s = 10.0, yaw_deg = 10.0, tilt_deg = 5.0;
  Eigen::Vector3d direction_cam = Eigen::Vector3d::UnitX();
  int steps = 6;
  void check() const;
  template <class Archive>
  void visit(Archive& a) {
    a("range_m", range_m, "range of the ring centre at the start");
    a.scaled("speed_mm_s", speed_m_s, 1e-3, "drift speed (the paper's hard case: 1.5 mm/s)");
    a("duration_s", duration_s, "");
    a("yaw_deg", yaw_deg, "about camera y");
    a("tilt_deg", tilt_deg, "about camera x");
    a("direction_cam", direction_cam, "drift direction in the camera frame");
    a("steps", steps, "waypoints along the way");
  }
};
struct RandomTrajectoryOptions {  // seeded smooth motion inside a workspace box, for datasets
  std::uint64_t seed = 1;
  Eigen::Vector3d box_min_cam_m{-0.15, -0.10, 0.45}, box_max_cam_m{0.15, 0.10, 0.9};
  double max_yaw_deg = 40.0, max_tilt_deg = 30.0;
  double speed_m_s = 0.08, angular_speed_deg_s = 20.0;
  int waypoints = 8;
  void check() const;
  template <class Archive>
  void visit(Archive& a) {
    a("seed", seed, "of the motion's draws");
    a("box_min_cam_m", box_min_cam_m, "the workspace box the ring centre stays in, camera frame");
    a("box_max_cam_m", box_max_cam_m, "");
    a("max_yaw_deg", max_yaw_deg, "about camera y, either way");
    a("max_tilt_deg", max_tilt_deg, "about camera x, either way");
    a("speed_m_s", speed_m_s, "mean speed between waypoints");
    a("angular_speed_deg_s", angular_speed_deg_s, "mean turn rate between waypoints");
    a("waypoints", waypoints, "how many poses are drawn");
  }
};

// Each generator's options, one of them in use (a scenario's trajectory_kind).
struct TrajectoryGenerators {
  ApproachOptions approach;
  FlyAroundOptions fly_around;
  TiltSweepOptions tilt_sweep;
  SlowDriftOptions slow_drift;
  RandomTrajectoryOptions random;
};

TrajectorySpec generateApproach(const ApproachOptions& o);
TrajectorySpec generateFlyAround(const FlyAroundOptions& o);
TrajectorySpec generateTiltSweep(const TiltSweepOptions& o);
TrajectorySpec generateSlowDrift(const SlowDriftOptions& o);
TrajectorySpec generateRandom(const RandomTrajectoryOptions& o);

}  // namespace leo::sim
