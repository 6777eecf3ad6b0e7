#pragma once
// Warps from the unit square to directions, and the local shading frame (z = normal).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace leo::render {

// v / |v| with one division (Eigen's normalized() divides each component: three on the hot paths).
inline Eigen::Vector3d unit(const Eigen::Vector3d& v) { return v * (1.0 / std::sqrt(v.squaredNorm())); }

struct Frame3 {
  Eigen::Vector3d t, b, n;                             // orthonormal, right-handed
  static Frame3 fromNormal(const Eigen::Vector3d& n);  // Duff et al. 2017, branchless
  static Frame3 fromNormalTangent(const Eigen::Vector3d& n, const Eigen::Vector3d& tangent);
  Eigen::Vector3d toLocal(const Eigen::Vector3d& v) const { return {v.dot(t), v.dot(b), v.dot(n)}; }
  Eigen::Vector3d toWorld(const Eigen::Vector3d& v) const { return v.x() * t + v.y() * b + v.z() * n; }
};

// (cos 2πu, sin 2πu), to 3.5 ulp: SLEEF's two-lane kernel, a third of libm's sincos on every
// sampled direction (6 % of a frame went to it).
Eigen::Vector2d cosSinTwoPi(double u);

inline Eigen::Vector3d sampleCosineHemisphere(double u1, double u2) {
  const double r = std::sqrt(u1);
  const Eigen::Vector2d cs = cosSinTwoPi(u2);
  return {r * cs.x(), r * cs.y(), std::sqrt(std::max(0.0, 1.0 - u1))};
}
inline double cosineHemispherePdf(double cos_theta) { return cos_theta > 0.0 ? cos_theta / M_PI : 0.0; }

// Uniform direction in the cone of half-angle θmax around +z. one_minus_cos_max = 1 - cos θmax is
// passed in (computed as 2 sin²(θmax/2)) so a 0.27° sun keeps its 1e-5 in double precision.
inline Eigen::Vector3d sampleUniformCone(double u1, double u2, double one_minus_cos_max) {
  const double one_minus_cos = u1 * one_minus_cos_max;
  const double cos_theta = 1.0 - one_minus_cos;
  const double sin_theta = std::sqrt(std::max(0.0, one_minus_cos * (2.0 - one_minus_cos)));
  const Eigen::Vector2d cs = cosSinTwoPi(u2);
  return {sin_theta * cs.x(), sin_theta * cs.y(), cos_theta};
}
inline double uniformConePdf(double one_minus_cos_max) { return 1.0 / (2.0 * M_PI * one_minus_cos_max); }

inline Eigen::Vector2d sampleUniformDisk(double u1, double u2) {
  const double r = std::sqrt(u1);
  return r * cosSinTwoPi(u2);
}

// Tent filter of radius 1 px, sampled exactly (so every sample has weight 1).
inline double sampleTent(double u) { return u < 0.5 ? std::sqrt(2.0 * u) - 1.0 : 1.0 - std::sqrt(2.0 - 2.0 * u); }

inline double powerHeuristic(double pdf_a, double pdf_b) {
  const double a = pdf_a * pdf_a, b = pdf_b * pdf_b;
  return a + b > 0.0 ? a / (a + b) : 0.0;
}

}  // namespace leo::render
