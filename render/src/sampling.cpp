#include "leo/render/sampling.h"

#include <Eigen/Geometry>

namespace leo::render {

Frame3 Frame3::fromNormal(const Eigen::Vector3d& n) {
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z());
  const double b = n.x() * n.y() * a;
  return {{1.0 + sign * n.x() * n.x() * a, sign * b, -sign * n.x()}, {b, sign + n.y() * n.y() * a, -n.y()}, n};
}

Frame3 Frame3::fromNormalTangent(const Eigen::Vector3d& n, const Eigen::Vector3d& tangent) {
  const Eigen::Vector3d t = tangent - n * n.dot(tangent);
  if (t.squaredNorm() < 1e-20) return fromNormal(n);
  const Eigen::Vector3d tn = t.normalized();
  return {tn, n.cross(tn), n};
}

}  // namespace leo::render
