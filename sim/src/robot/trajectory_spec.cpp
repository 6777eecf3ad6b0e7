#include "leo/sim/robot/trajectory_spec.h"

#include <fmt/format.h>

#include <cmath>

#include "leo/core/error.h"
#include "leo/core/rng.h"
#include "leo/core/angle.h"

namespace leo::sim {
namespace {

std::string describe(const PoseTarget& p) {
  const Eigen::Vector3d t = p.pose.translation();
  return fmt::format("{} at [{:.4g}, {:.4g}, {:.4g}] m in the {} frame", p.body == PoseTarget::Body::kRing ? "ring" : "mock-up", t.x(),
                     t.y(), t.z(), p.frame == PoseTarget::Frame::kCamera ? "camera" : "world");
}

void requirePositive(const char* field, double v) {
  if (!(v > 0.0)) throw OptionError(field, "a number > 0", fmt::format("{}", v));
}
void requireSteps(int steps) {
  if (steps < 2 || steps > 10000) throw OptionError("steps", "an integer in 2..10000", std::to_string(steps));
}

TrajectoryWaypointSpec ringWaypoint(const Eigen::Isometry3d& cam_from_ring, double time_s, const std::string& label) {
  TrajectoryWaypointSpec w;
  w.pose = PoseTarget{PoseTarget::Frame::kCamera, PoseTarget::Body::kRing, cam_from_ring};
  w.time_s = time_s;
  w.label = label;
  return w;
}
}  // namespace

JointTrajectory buildTrajectory(const TrajectorySpec& spec, const BenchGeometry& bench) {
  std::vector<JointWaypoint> joints;
  Joints q_prev = bench.home_q;
  for (const auto& w : spec.waypoints) {
    JointWaypoint jw;
    jw.time_s = w.time_s;
    jw.pause_s = w.pause_s;
    jw.label = w.label;
    if (w.joints) {
      jw.q = *w.joints;
    } else {
      const PoseTarget& p = *w.pose;
      const Eigen::Isometry3d frame = p.frame == PoseTarget::Frame::kCamera ? bench.world_from_cam : Eigen::Isometry3d::Identity();
      const Eigen::Isometry3d body_from_mockup =
          p.body == PoseTarget::Body::kRing ? bench.mockup_from_ring.inverse() : Eigen::Isometry3d::Identity();
      const auto q = bench.jointsForMockup(frame * p.pose * body_from_mockup, q_prev);
      if (!q) throw OptionError(w.label, "a pose within the UR5e's reach and joint limits", describe(p));
      jw.q = *q;
    }
    q_prev = jw.q;
    joints.push_back(jw);
  }
  return JointTrajectory::fromWaypoints(joints, bench.limits, spec.timing);
}

Eigen::Matrix3d ringFacingCamera() { return Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix(); }

Eigen::Isometry3d ringPoseInCamera(const Eigen::Vector3d& centre_cam, double yaw_rad, double tilt_rad) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitX())).toRotationMatrix() *
      ringFacingCamera();
  t.translation() = centre_cam;
  return t;
}

void ApproachOptions::check() const {
  requirePositive("from_range_m", from_range_m);
  requirePositive("to_range_m", to_range_m);
  requirePositive("duration_s", duration_s);
  requireSteps(steps);
}
void FlyAroundOptions::check() const {
  requirePositive("range_m", range_m);
  requirePositive("duration_s", duration_s);
  if (!(std::abs(from_deg) < 90.0)) throw OptionError("from_deg", "an angle in (-90, 90)", fmt::format("{}", from_deg));
  if (!(std::abs(to_deg) < 90.0)) throw OptionError("to_deg", "an angle in (-90, 90)", fmt::format("{}", to_deg));
  requireSteps(steps);
}
void TiltSweepOptions::check() const {
  requirePositive("range_m", range_m);
  requirePositive("duration_s", duration_s);
  requirePositive("cycles", cycles);
  if (!(amplitude_deg > 0.0 && amplitude_deg < 90.0))
    throw OptionError("amplitude_deg", "an angle in (0, 90)", fmt::format("{}", amplitude_deg));
  requireSteps(steps);
}
void SlowDriftOptions::check() const {
  requirePositive("range_m", range_m);
  requirePositive("speed_m_s", speed_m_s);
  requirePositive("duration_s", duration_s);
  if (!(direction_cam.norm() > 0.0)) throw OptionError("direction_cam", "a non-zero vector", "[0, 0, 0]");
  requireSteps(steps);
}
void RandomTrajectoryOptions::check() const {
  for (int i = 0; i < 3; ++i)
    if (!(box_max_cam_m[i] >= box_min_cam_m[i]))
      throw OptionError("box_max_cam_m", "each coordinate >= box_min_cam_m's", fmt::format("{}", box_max_cam_m[i]));
  if (!(box_min_cam_m.z() > 0.0))
    throw OptionError("box_min_cam_m", "a box in front of the camera (z > 0)", fmt::format("z = {}", box_min_cam_m.z()));
  requirePositive("speed_m_s", speed_m_s);
  requirePositive("angular_speed_deg_s", angular_speed_deg_s);
  if (waypoints < 2 || waypoints > 10000) throw OptionError("waypoints", "an integer in 2..10000", std::to_string(waypoints));
}

TrajectorySpec generateApproach(const ApproachOptions& o) {
  o.check();
  TrajectorySpec spec;
  for (int i = 0; i < o.steps; ++i) {
    const double s = static_cast<double>(i) / (o.steps - 1);
    const double range = o.from_range_m + s * (o.to_range_m - o.from_range_m);
    spec.waypoints.push_back(ringWaypoint(
        ringPoseInCamera({o.offset_m.x(), o.offset_m.y(), range}, o.yaw_deg * kRadiansPerDegree, o.tilt_deg * kRadiansPerDegree),
        s * o.duration_s, fmt::format("approach (pose {} of {})", i + 1, o.steps)));
  }
  return spec;
}

TrajectorySpec generateFlyAround(const FlyAroundOptions& o) {
  o.check();
  TrajectorySpec spec;
  for (int i = 0; i < o.steps; ++i) {
    const double s = static_cast<double>(i) / (o.steps - 1);
    const double yaw = (o.from_deg + s * (o.to_deg - o.from_deg)) * kRadiansPerDegree;
    spec.waypoints.push_back(ringWaypoint(ringPoseInCamera({0.0, 0.0, o.range_m}, yaw, o.tilt_deg * kRadiansPerDegree), s * o.duration_s,
                                          fmt::format("fly_around (pose {} of {})", i + 1, o.steps)));
  }
  return spec;
}

TrajectorySpec generateTiltSweep(const TiltSweepOptions& o) {
  o.check();
  TrajectorySpec spec;
  for (int i = 0; i < o.steps; ++i) {
    const double s = static_cast<double>(i) / (o.steps - 1);
    // -A → +A → -A per cycle, starting and ending at rest (a sine would start at full rate).
    const double tilt = -o.amplitude_deg * kRadiansPerDegree * std::cos(2.0 * M_PI * o.cycles * s);
    spec.waypoints.push_back(ringWaypoint(ringPoseInCamera({0.0, 0.0, o.range_m}, o.yaw_deg * kRadiansPerDegree, tilt), s * o.duration_s,
                                          fmt::format("tilt_sweep (pose {} of {})", i + 1, o.steps)));
  }
  return spec;
}

TrajectorySpec generateSlowDrift(const SlowDriftOptions& o) {
  o.check();
  TrajectorySpec spec;
  const Eigen::Vector3d dir = o.direction_cam.normalized();
  const double length = o.speed_m_s * o.duration_s;
  for (int i = 0; i < o.steps; ++i) {
    const double s = static_cast<double>(i) / (o.steps - 1);
    const Eigen::Vector3d centre = Eigen::Vector3d(0.0, 0.0, o.range_m) + (s - 0.5) * length * dir;
    spec.waypoints.push_back(ringWaypoint(ringPoseInCamera(centre, o.yaw_deg * kRadiansPerDegree, o.tilt_deg * kRadiansPerDegree),
                                          s * o.duration_s, fmt::format("slow_drift (pose {} of {})", i + 1, o.steps)));
  }
  return spec;
}

TrajectorySpec generateRandom(const RandomTrajectoryOptions& o) {
  o.check();
  TrajectorySpec spec;
  double t = 0.0;
  Eigen::Vector3d prev_centre;
  double prev_yaw = 0.0, prev_tilt = 0.0;
  for (int i = 0; i < o.waypoints; ++i) {
    RandomSequence rng(o.seed, RngStream::kTrajectory, static_cast<std::uint64_t>(i));
    Eigen::Vector3d centre;
    for (int k = 0; k < 3; ++k) centre[k] = rng.uniform(o.box_min_cam_m[k], o.box_max_cam_m[k]);
    const double yaw = rng.uniform(-o.max_yaw_deg, o.max_yaw_deg) * kRadiansPerDegree;
    const double tilt = rng.uniform(-o.max_tilt_deg, o.max_tilt_deg) * kRadiansPerDegree;
    if (i > 0) {
      // Time the move so neither the linear nor the angular speed exceeds its target on average;
      // the quintic's peak is 1.875× that, inside the joint limits for bench-sized moves.
      const double linear_s = (centre - prev_centre).norm() / o.speed_m_s;
      const double angular_s = std::max(std::abs(yaw - prev_yaw), std::abs(tilt - prev_tilt)) / (o.angular_speed_deg_s * kRadiansPerDegree);
      t += std::max({linear_s, angular_s, 0.5});
    }
    spec.waypoints.push_back(
        ringWaypoint(ringPoseInCamera(centre, yaw, tilt), t, fmt::format("random (pose {} of {})", i + 1, o.waypoints)));
    prev_centre = centre, prev_yaw = yaw, prev_tilt = tilt;
  }
  return spec;
}

}  // namespace leo::sim
