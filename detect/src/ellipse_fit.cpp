#include "leo/detect/ellipse_fit.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>

namespace leo::detect {

std::optional<PointNormalisation> normalisePoints(const std::vector<Eigen::Vector2d>& points) {
  if (points.empty()) return std::nullopt;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  double spread = 0.0;
  for (const auto& p : points) spread += (p - mean).norm();
  spread /= static_cast<double>(points.size());
  if (!(spread > 0.0)) return std::nullopt;
  const double k = std::sqrt(2.0) / spread;
  PointNormalisation n{Eigen::Matrix3d::Identity(), {}};
  n.pixel_to_normalised(0, 0) = n.pixel_to_normalised(1, 1) = k;
  n.pixel_to_normalised(0, 2) = -k * mean.x();
  n.pixel_to_normalised(1, 2) = -k * mean.y();
  n.points.reserve(points.size());
  for (const auto& p : points) n.points.push_back((p - mean) * k);
  return n;
}

std::optional<Conic> fitEllipseConic(const std::vector<Eigen::Vector2d>& points) {
  const size_t n = points.size();
  if (n < 6) return std::nullopt;
  // Normalised points keep the scatter matrix well conditioned.
  const auto norm = normalisePoints(points);
  if (!norm) return std::nullopt;
  Eigen::MatrixXd D1(n, 3), D2(n, 3);
  for (size_t i = 0; i < n; ++i) {
    const double x = norm->points[i].x(), y = norm->points[i].y();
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
  constexpr double kRealTolerance = 1e-9;  // relative: an eigenvalue with more imaginary part is complex
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d v = eig.eigenvectors().col(i).real();
    if (std::abs(eig.eigenvalues()[i].imag()) > kRealTolerance * (1.0 + std::abs(eig.eigenvalues()[i].real()))) continue;
    if (4.0 * v[0] * v[2] - v[1] * v[1] > 0.0) best = i;
  }
  if (best < 0) return std::nullopt;
  const Eigen::Vector3d a1 = eig.eigenvectors().col(best).real();
  const Eigen::Vector3d a2 = T * a1;
  const Conic normalised = conicFromCoefficients(a1[0], a1[1], a1[2], a2[0], a2[1], a2[2]);
  const Eigen::Matrix3d& N = norm->pixel_to_normalised;
  const Conic c = N.transpose() * normalised * N;
  return c / c.norm();
}

std::optional<Ellipse> fitEllipse(const std::vector<Eigen::Vector2d>& points) {
  const auto c = fitEllipseConic(points);
  if (!c) return std::nullopt;
  return ellipseFromConic(*c);
}

Ellipse refineEllipseGeometric(const Ellipse& start, const std::vector<Eigen::Vector2d>& points, int iterations) {
  using Vec5 = Eigen::Matrix<double, 5, 1>;
  auto toEllipse = [](const Vec5& x) {
    Ellipse e;
    e.centre_px = {x[0], x[1]};
    e.semi_major_px = std::abs(x[2]);
    e.semi_minor_px = std::abs(x[3]);
    e.angle_rad = x[4];
    return e;
  };
  auto residuals = [&](const Vec5& x) {
    const Ellipse e = toEllipse(x);
    Eigen::VectorXd r(static_cast<Eigen::Index>(points.size()));
    for (size_t i = 0; i < points.size(); ++i) r[static_cast<Eigen::Index>(i)] = signedGeometricDistance(e, points[i]);
    return r;
  };
  if (points.size() < 6) return start;
  Vec5 x;
  x << start.centre_px.x(), start.centre_px.y(), start.semi_major_px, start.semi_minor_px, start.angle_rad;
  Eigen::VectorXd r = residuals(x);
  double cost = r.squaredNorm(), lambda = 1e-3;
  for (int it = 0; it < iterations; ++it) {
    Eigen::MatrixXd J(r.size(), 5);
    for (int k = 0; k < 5; ++k) {
      Vec5 xp = x;
      const double h = 1e-6 * std::max(1.0, std::abs(x[k]));
      xp[k] += h;
      J.col(k) = (residuals(xp) - r) / h;
    }
    const Eigen::Matrix<double, 5, 5> JtJ = J.transpose() * J;
    const Vec5 g = J.transpose() * r;
    bool accepted = false, converged = false;
    for (int tries = 0; tries < 10; ++tries) {
      Eigen::Matrix<double, 5, 5> A = JtJ;
      A.diagonal() *= 1.0 + lambda;
      const Vec5 xn = x + A.ldlt().solve(-g);
      const Eigen::VectorXd rn = residuals(xn);
      const double cn = rn.squaredNorm();
      if (cn < cost) {
        converged = cost - cn < 1e-12 * cost;
        x = xn, r = rn, cost = cn;
        constexpr double kMinDamping = 1e-9;  // Levenberg–Marquardt's λ never reaches 0 (Gauss–Newton on a flat cost)
        lambda = std::max(kMinDamping, lambda * 0.3);
        accepted = true;
        break;
      }
      lambda *= 10.0;
    }
    if (!accepted || converged) break;
  }
  return toEllipse(x).canonical();
}

}  // namespace leo::detect
