#include "leo/detect/ring_pose.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace leo::detect {

std::array<CirclePose, 2> circlePosesFromConic(const Conic& conic_px, const Eigen::Matrix3d& K, double radius_m) {
  // Only an image ellipse is the image of a whole circle in front of the camera; a hyperbola's cone
  // has the same eigen-signature (a circle crossing the camera plane), so test the image conic.
  if (!(conic_px.topLeftCorner<2, 2>().determinant() > 0.0)) throw std::invalid_argument("the conic is not an ellipse");
  // The viewing cone in normalised camera coordinates: X^T Q X = 0.
  Eigen::Matrix3d Q = K.transpose() * conic_px * K;
  Q = 0.5 * (Q + Q.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(Q);
  Eigen::Vector3d l = eig.eigenvalues();  // ascending
  Eigen::Matrix3d V = eig.eigenvectors();
  // Signature (+, +, -): flip the sign if two eigenvalues are negative.
  if ((l.array() < 0.0).count() == 2) {
    Q = -Q;
    l = -l;
    V = V.rowwise().reverse().eval();
    l = l.reverse().eval();
  }
  // Now l ascending with l[0] < 0 < l[1] <= l[2]: name them λ3 < 0 < λ2 <= λ1.
  const double l3 = l[0], l2 = l[1], l1 = l[2];
  if (!(l3 < 0.0 && l2 > 0.0)) throw std::invalid_argument("the conic is not the image of an ellipse");
  const Eigen::Vector3d e1 = V.col(2), e3 = V.col(0);  // e2 = V.col(1) spans the circle's chord axis
  // Q - λ2 I = (λ1-λ2) x² + (λ3-λ2) z² = (a x - b z)(a x + b z) in the eigenframe, so every plane
  // a x ± b z = d cuts the cone in a circle (it lies on a sphere there).
  const double a = std::sqrt(std::max(0.0, l1 - l2)), b = std::sqrt(l2 - l3);
  std::array<CirclePose, 2> poses;
  for (int s = 0; s < 2; ++s) {
    const double sign = s == 0 ? 1.0 : -1.0;
    // Plane m·X = d with m = (a·sign, 0, b); on it λ2 |X|² + d (a·sign·x - b z) = 0: the sphere with
    // centre sph and radius |sph|.
    const Eigen::Vector3d m(sign * a, 0.0, b);
    const Eigen::Vector3d sph = -(1.0 / (2.0 * l2)) * Eigen::Vector3d(sign * a, 0.0, -b);  // for d = 1
    const double m2 = m.squaredNorm();
    const Eigen::Vector3d c = sph + ((1.0 - m.dot(sph)) / m2) * m;  // circle centre (d = 1)
    const double rho2 = sph.squaredNorm() - std::pow(1.0 - m.dot(sph), 2) / m2;
    if (!(rho2 > 0.0)) throw std::invalid_argument("degenerate circle section");
    double scale = radius_m / std::sqrt(rho2);  // the cone is scale-free: d = scale
    Eigen::Vector3d centre = scale * (e1 * c.x() + e3 * c.z());
    if (centre.z() < 0.0) centre = -centre;  // d of the other sign: in front of the camera
    Eigen::Vector3d normal = (e1 * m.x() + e3 * m.z()).normalized();
    if (normal.dot(centre) > 0.0) normal = -normal;  // towards the camera
    const Eigen::Vector3d img = K * centre;
    poses[static_cast<size_t>(s)] = {centre, normal, img.head<2>() / img.z()};
  }
  return poses;
}

}  // namespace leo::detect
