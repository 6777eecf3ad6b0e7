#include "leo/detect/ellipse_fit.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>

namespace leo::detect {

std::optional<Conic> fitEllipseConic(const std::vector<Eigen::Vector2d>& points) {
  const size_t n = points.size();
  if (n < 6) return std::nullopt;
  // Normalise: centroid to the origin, mean distance √2, so the scatter matrix is well conditioned.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(n);
  double spread = 0.0;
  for (const auto& p : points) spread += (p - mean).norm();
  spread /= static_cast<double>(n);
  if (!(spread > 0.0)) return std::nullopt;
  const double k = std::sqrt(2.0) / spread;

  Eigen::MatrixXd D1(n, 3), D2(n, 3);
  for (size_t i = 0; i < n; ++i) {
    const double x = (points[i].x() - mean.x()) * k, y = (points[i].y() - mean.y()) * k;
    const auto r = static_cast<Eigen::Index>(i);
    D1.row(r) << x * x, x * y, y * y;
    D2.row(r) << x, y, 1.0;
  }
  const Eigen::Matrix3d S1 = D1.transpose() * D1, S2 = D1.transpose() * D2, S3 = D2.transpose() * D2;
  const Eigen::FullPivLU<Eigen::Matrix3d> S3lu(S3);
  if (!S3lu.isInvertible()) return std::nullopt;
  const Eigen::Matrix3d T = -S3lu.solve(S2.transpose());
  const Eigen::Matrix3d M0 = S1 + S2 * T;
  Eigen::Matrix3d M;  // C1^-1 M0 with C1 the ellipse constraint 4ac - b² = 1
  M.row(0) = M0.row(2) / 2.0;
  M.row(1) = -M0.row(1);
  M.row(2) = M0.row(0) / 2.0;
  Eigen::EigenSolver<Eigen::Matrix3d> eig(M);
  int best = -1;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d v = eig.eigenvectors().col(i).real();
    if (std::abs(eig.eigenvalues()[i].imag()) > 1e-9 * (1.0 + std::abs(eig.eigenvalues()[i].real()))) continue;
    if (4.0 * v[0] * v[2] - v[1] * v[1] > 0.0) best = i;
  }
  if (best < 0) return std::nullopt;
  const Eigen::Vector3d a1 = eig.eigenvectors().col(best).real();
  const Eigen::Vector3d a2 = T * a1;
  const Conic normalised = conicFromCoefficients(a1[0], a1[1], a1[2], a2[0], a2[1], a2[2]);
  Eigen::Matrix3d N = Eigen::Matrix3d::Identity();  // pixel → normalised
  N(0, 0) = N(1, 1) = k;
  N(0, 2) = -k * mean.x();
  N(1, 2) = -k * mean.y();
  const Conic c = N.transpose() * normalised * N;
  return c / c.norm();
}

std::optional<Ellipse> fitEllipse(const std::vector<Eigen::Vector2d>& points) {
  const auto c = fitEllipseConic(points);
  if (!c) return std::nullopt;
  return ellipseFromConic(*c);
}

}  // namespace leo::detect
