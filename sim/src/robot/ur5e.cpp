#include "leo/sim/robot/ur5e.h"

#include <cmath>
#include <string>

#include "leo/core/error.h"
#include "leo/core/angle.h"

namespace leo::sim {
namespace {

Eigen::Isometry3d dhTransform(const DhRow& row, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(row.alpha_rad), sa = std::sin(row.alpha_rad);
  Eigen::Matrix4d m;
  m << ct, -st * ca, st * sa, row.a_m * ct,  //
      st, ct * ca, -ct * sa, row.a_m * st,   //
      0.0, sa, ca, row.d_m,                  //
      0.0, 0.0, 0.0, 1.0;
  Eigen::Isometry3d t;
  t.matrix() = m;
  return t;
}

double wrapPi(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

}  // namespace

void Ur5eLimits::check() const {
  if (!(position_rad > 0.0 && position_rad <= 2.0 * M_PI + 1e-12))
    throw OptionError("position_deg", "a number in (0, 360]", std::to_string(degreesFromRadians(position_rad)));
  if (!(speed_rad_s > 0.0 && speed_rad_s <= M_PI + 1e-12))
    throw OptionError("speed_deg_s", "a number in (0, 180] (the UR5e joint limit)", std::to_string(degreesFromRadians(speed_rad_s)));
  if (!(acceleration_rad_s2 > 0.0))
    throw OptionError("acceleration_deg_s2", "a number > 0", std::to_string(degreesFromRadians(acceleration_rad_s2)));
}

const std::array<DhRow, 6>& Ur5e::dh() {
  static const std::array<DhRow, 6> table{{{0.0, 0.1625, M_PI / 2},
                                           {-0.425, 0.0, 0.0},
                                           {-0.3922, 0.0, 0.0},
                                           {0.0, 0.1333, M_PI / 2},
                                           {0.0, 0.0997, -M_PI / 2},
                                           {0.0, 0.0996, 0.0}}};
  return table;
}

const std::array<const char*, 6>& Ur5e::jointNames() {
  static const std::array<const char*, 6> names{{"base", "shoulder", "elbow", "wrist_1", "wrist_2", "wrist_3"}};
  return names;
}

std::array<Eigen::Isometry3d, 7> Ur5e::baseFromLinks(const Joints& q) {
  std::array<Eigen::Isometry3d, 7> frames;
  frames[0] = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i)
    frames[static_cast<size_t>(i + 1)] = frames[static_cast<size_t>(i)] * dhTransform(dh()[static_cast<size_t>(i)], q[i]);
  return frames;
}

Eigen::Isometry3d Ur5e::baseFromFlange(const Joints& q) { return baseFromLinks(q)[6]; }

std::vector<Joints> Ur5e::inverse(const Eigen::Isometry3d& base_from_flange, double q6_hint) {
  const auto& t = dh();
  const double a2 = t[1].a_m, a3 = t[2].a_m, d4 = t[3].d_m, d6 = t[5].d_m;
  const Eigen::Matrix3d R = base_from_flange.linear();
  const Eigen::Vector3d p06 = base_from_flange.translation();
  const Eigen::Vector3d p05 = p06 - d6 * R.col(2);
  std::vector<Joints> solutions;

  const double r05 = std::hypot(p05.x(), p05.y());
  if (r05 < std::abs(d4)) return solutions;  // wrist centre inside the shoulder-offset cylinder
  const double phi1 = std::atan2(p05.y(), p05.x());
  const double phi2 = std::acos(std::clamp(d4 / r05, -1.0, 1.0));
  for (const double s1sign : {1.0, -1.0}) {
    const double q1 = phi1 + s1sign * phi2 + M_PI / 2;
    const double s1 = std::sin(q1), c1 = std::cos(q1);
    const double c5 = (p06.x() * s1 - p06.y() * c1 - d4) / d6;
    if (std::abs(c5) > 1.0 + 1e-12) continue;
    const double q5base = std::acos(std::clamp(c5, -1.0, 1.0));
    for (const double s5sign : {1.0, -1.0}) {
      const double q5 = s5sign * q5base;
      const double s5 = std::sin(q5);
      double q6 = q6_hint;
      if (std::abs(s5) > 1e-10) {
        // x and y axes of the base frame expressed in the flange frame: rows of R.
        q6 = std::atan2((-R(0, 1) * s1 + R(1, 1) * c1) / s5, (R(0, 0) * s1 - R(1, 0) * c1) / s5);
      }
      // Strip joints 1, 5, 6 to get frame 4 in frame 1; joints 2–4 are then a planar 3R chain.
      const Eigen::Isometry3d T01 = dhTransform(t[0], q1);
      const Eigen::Isometry3d T45 = dhTransform(t[4], q5);
      const Eigen::Isometry3d T56 = dhTransform(t[5], q6);
      const Eigen::Isometry3d T14 = T01.inverse() * base_from_flange * (T45 * T56).inverse();
      // In frame 1 the shoulder–elbow–wrist_1 chain is planar in x1–y1 (joints 2–4 turn about z1):
      // p14 = (a2 c2 + a3 c23, a2 s2 + a3 s23, d4).
      const Eigen::Vector3d p14 = T14.translation();
      const double r14 = std::hypot(p14.x(), p14.y());
      const double c3 = (r14 * r14 - a2 * a2 - a3 * a3) / (2.0 * a2 * a3);
      if (std::abs(c3) > 1.0 + 1e-12) continue;
      const double q3base = std::acos(std::clamp(c3, -1.0, 1.0));
      for (const double s3sign : {1.0, -1.0}) {
        const double q3 = s3sign * q3base;
        const double q2 = std::atan2(p14.y(), p14.x()) - std::atan2(a3 * std::sin(q3), a2 + a3 * std::cos(q3));
        const Eigen::Isometry3d T12 = dhTransform(t[1], q2);
        const Eigen::Isometry3d T23 = dhTransform(t[2], q3);
        const Eigen::Isometry3d T34 = (T12 * T23).inverse() * T14;
        const double q4 = std::atan2(T34(1, 0), T34(0, 0));
        Joints q;
        q << wrapPi(q1), wrapPi(q2), wrapPi(q3), wrapPi(q4), wrapPi(q5), wrapPi(q6);
        solutions.push_back(q);
        if (q3base == 0.0) break;  // elbow straight: both signs coincide
      }
      if (q5base == 0.0) break;
    }
  }
  return solutions;
}

std::optional<Joints> Ur5e::inverseNearest(const Eigen::Isometry3d& base_from_flange, const Joints& q_ref, const Ur5eLimits& limits) {
  std::optional<Joints> best;
  double best_distance = 0.0;
  for (Joints q : inverse(base_from_flange, q_ref[5])) {
    bool within = true;
    for (int j = 0; j < 6; ++j) {
      // Joints turn ±360°, so each angle has several representatives: take the one nearest q_ref.
      q[j] += 2.0 * M_PI * std::round((q_ref[j] - q[j]) / (2.0 * M_PI));
      if (std::abs(q[j]) > limits.position_rad) q[j] -= 2.0 * M_PI * std::copysign(1.0, q[j]);
      within = within && std::abs(q[j]) <= limits.position_rad;
    }
    if (!within) continue;
    const double distance = (q - q_ref).norm();
    if (!best || distance < best_distance) best = q, best_distance = distance;
  }
  return best;
}

}  // namespace leo::sim
