#include "leo/render/sampling.h"

#include <sleef.h>

#include <Eigen/Geometry>

namespace leo::render {

Eigen::Vector2d cosSinTwoPi(double u) {
  // sincospi(2u); both lanes the same angle (the two-lane kernel beats the scalar entry points).
  const __m128d x = _mm_set1_pd(2.0 * u);
  const Sleef___m128d_2 r = Sleef_sincospid2_u35(x);
  return {_mm_cvtsd_f64(r.y), _mm_cvtsd_f64(r.x)};
}

Frame3 Frame3::fromNormal(const Eigen::Vector3d& n) {
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z());
  const double b = n.x() * n.y() * a;
  return {{1.0 + sign * n.x() * n.x() * a, sign * b, -sign * n.x()}, {b, sign + n.y() * n.y() * a, -n.y()}, n};
}

Frame3 Frame3::fromNormalTangent(const Eigen::Vector3d& n, const Eigen::Vector3d& tangent) {
  const Eigen::Vector3d t = tangent - n * n.dot(tangent);
  if (t.squaredNorm() < 1e-20) return fromNormal(n);
  const Eigen::Vector3d tn = unit(t);
  return {tn, n.cross(tn), n};
}

}  // namespace leo::render
