#pragma once
// The bench's kinematic chain: world ← robot base ← (UR5e) ← flange ← mock-up ← ring, and
// world ← camera (the hand-eye result). Everything the ground truth needs, nothing it does not.
#include <Eigen/Geometry>
#include <optional>

#include "leo/render/camera_model.h"
#include "leo/sim/bench/docking_port.h"
#include "leo/sim/robot/ur5e.h"

namespace leo::sim {

struct BenchGeometry {
  render::CameraIntrinsics camera;
  Eigen::Isometry3d world_from_cam = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d flange_from_mockup = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d mockup_from_ring = Eigen::Isometry3d::Identity();
  Ur5eLimits limits;
  Joints home_q = Joints::Zero();  // IK picks the solution nearest this for the first pose
  DockingPortGeometry port;

  Eigen::Isometry3d worldFromMockup(const Joints& q) const { return world_from_base * Ur5e::baseFromFlange(q) * flange_from_mockup; }
  Eigen::Isometry3d camFromRing(const Joints& q) const { return world_from_cam.inverse() * worldFromMockup(q) * mockup_from_ring; }
  // Joint angles that put the mock-up at world_from_mockup, nearest q_ref; nullopt when unreachable.
  std::optional<Joints> jointsForMockup(const Eigen::Isometry3d& world_from_mockup, const Joints& q_ref) const {
    const Eigen::Isometry3d base_from_flange = world_from_base.inverse() * world_from_mockup * flange_from_mockup.inverse();
    return Ur5e::inverseNearest(base_from_flange, q_ref, limits);
  }
};

}  // namespace leo::sim
