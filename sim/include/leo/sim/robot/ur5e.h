#pragma once
// UR5e kinematics from Universal Robots' published DH table (docs/physics.md): forward kinematics
// for every joint frame, and the closed-form inverse kinematics of the UR family (the wrist-centre
// decomposition of Hawkins, "Analytic Inverse Kinematics for the Universal Robots UR-5/UR-10
// Arms", 2013) giving all up-to-8 solutions.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>
#include "leo/core/angle.h"

namespace leo::sim {

using Joints = Eigen::Matrix<double, 6, 1>;

struct DhRow {
  double a_m, d_m, alpha_rad;
};

struct Ur5eLimits {
  double position_rad = 2.0 * M_PI;  // ±360°
  double speed_rad_s = M_PI;         // 180°/s, every joint
  // UR does not publish one joint acceleration limit; 400°/s² keeps scripted moves well inside what
  // the controller accepts. Configurable per bench.
  double acceleration_rad_s2 = radiansFromDegrees(400.0);
  void check() const;
  template <class Archive>
  void visit(Archive& a) {
    a.scaled("position_deg", position_rad, kRadiansPerDegree, "± per joint");
    a.scaled("speed_deg_s", speed_rad_s, kRadiansPerDegree, "per joint (the UR5e maximum)");
    a.scaled("acceleration_deg_s2", acceleration_rad_s2, kRadiansPerDegree, "per joint");
  }
};

class Ur5e {
 public:
  static const std::array<DhRow, 6>& dh();
  static const std::array<const char*, 6>& jointNames();

  static Eigen::Isometry3d baseFromFlange(const Joints& q);
  // base_from_link[i] for i = 0..6: link 0 is the base, link i the frame after joint i (6 = flange).
  static std::array<Eigen::Isometry3d, 7> baseFromLinks(const Joints& q);

  // All solutions with every angle in (-π, π]; empty when the pose is out of reach. Near the wrist
  // singularity (θ5 ≈ 0) θ6 is not determined; q6_hint is used for it.
  static std::vector<Joints> inverse(const Eigen::Isometry3d& base_from_flange, double q6_hint = 0.0);
  // The solution nearest q_ref (each joint shifted by multiples of 2π towards q_ref, within limits).
  static std::optional<Joints> inverseNearest(const Eigen::Isometry3d& base_from_flange, const Joints& q_ref,
                                              const Ur5eLimits& limits = {});
};

}  // namespace leo::sim
