#include "leo/detect/conic.h"

#include <Eigen/Dense>
#include <cmath>
#include <utility>

namespace leo::detect {

Eigen::Vector2d Ellipse::pointAt(double phase_rad) const {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  const double x = semi_major_px * std::cos(phase_rad), y = semi_minor_px * std::sin(phase_rad);
  return centre_px + Eigen::Vector2d(c * x - s * y, s * x + c * y);
}

std::vector<Eigen::Vector2d> Ellipse::sample(int count) const {
  std::vector<Eigen::Vector2d> points;
  points.reserve(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) points.push_back(pointAt(2.0 * M_PI * i / count));
  return points;
}

double Ellipse::area() const { return M_PI * semi_major_px * semi_minor_px; }

Ellipse Ellipse::canonical() const {
  Ellipse e = *this;
  if (e.semi_minor_px > e.semi_major_px) {
    std::swap(e.semi_major_px, e.semi_minor_px);
    e.angle_rad += M_PI / 2;
  }
  e.angle_rad = std::fmod(e.angle_rad, M_PI);
  if (e.angle_rad < 0.0) e.angle_rad += M_PI;
  return e;
}

Conic conicFromCoefficients(double A, double B, double C, double D, double E, double F) {
  Conic c;
  c << A, B / 2, D / 2, B / 2, C, E / 2, D / 2, E / 2, F;
  return c;
}

Conic conicFromEllipse(const Ellipse& e) {
  // Unit circle, scaled, rotated, translated: C = T^-T diag(1/a², 1/b², -1) T^-1.
  Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
  const double c = std::cos(e.angle_rad), s = std::sin(e.angle_rad);
  T.topLeftCorner<2, 2>() << c, -s, s, c;
  T.topRightCorner<2, 1>() = e.centre_px;
  const Eigen::Matrix3d Tinv = T.inverse();
  const Eigen::Vector3d d(1.0 / (e.semi_major_px * e.semi_major_px), 1.0 / (e.semi_minor_px * e.semi_minor_px), -1.0);
  return Tinv.transpose() * d.asDiagonal() * Tinv;
}

std::optional<Ellipse> ellipseFromConic(const Conic& conic) {
  const Conic c = 0.5 * (conic + conic.transpose());
  const Eigen::Matrix2d M = c.topLeftCorner<2, 2>();
  const Eigen::Vector2d b = c.topRightCorner<2, 1>();
  const double det = M.determinant();
  const double scale = M.norm();
  if (!(scale > 0.0) || !(det > 1e-14 * scale * scale)) return std::nullopt;  // not an ellipse
  const Eigen::Vector2d centre = -M.ldlt().solve(b);
  const double f_centre = c(2, 2) + b.dot(centre);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(M);
  const Eigen::Vector2d lambda = eig.eigenvalues();  // ascending
  const double s0 = -f_centre / lambda[0], s1 = -f_centre / lambda[1];
  if (!(s0 > 0.0 && s1 > 0.0)) return std::nullopt;  // imaginary
  Ellipse e;
  e.centre_px = centre;
  // Smaller |λ| ↔ longer axis; both λ have one sign here.
  const int major = std::abs(lambda[0]) < std::abs(lambda[1]) ? 0 : 1;
  e.semi_major_px = std::sqrt(major == 0 ? s0 : s1);
  e.semi_minor_px = std::sqrt(major == 0 ? s1 : s0);
  const Eigen::Vector2d axis = eig.eigenvectors().col(major);
  double angle = std::atan2(axis.y(), axis.x());
  if (angle < 0.0) angle += M_PI;
  if (angle >= M_PI) angle -= M_PI;
  e.angle_rad = angle;
  return e;
}

double sampsonDistance(const Conic& c, const Eigen::Vector2d& p) {
  const Eigen::Vector3d x(p.x(), p.y(), 1.0);
  const double value = x.dot(c * x);
  const Eigen::Vector2d grad = 2.0 * (c * x).head<2>();
  const double g = grad.norm();
  return g > 0.0 ? std::abs(value) / g : std::abs(value);
}

double geometricDistance(const Ellipse& e, const Eigen::Vector2d& p) {
  // Into the ellipse frame, first quadrant by symmetry; then Newton on the phase t minimising
  // |(a cos t, b sin t) - q|², started from the angle of q (Eberly's robust variant is not needed
  // for the aspect ratios RANSAC accepts).
  const double c = std::cos(e.angle_rad), s = std::sin(e.angle_rad);
  const Eigen::Vector2d d = p - e.centre_px;
  const double qx = std::abs(c * d.x() + s * d.y()), qy = std::abs(-s * d.x() + c * d.y());
  const double a = e.semi_major_px, b = e.semi_minor_px;
  double t = std::atan2(a * qy, b * qx);
  for (int i = 0; i < 30; ++i) {
    const double ct = std::cos(t), st = std::sin(t);
    const double f = (a * a - b * b) * st * ct - qx * a * st + qy * b * ct;
    const double df = (a * a - b * b) * (ct * ct - st * st) - qx * a * ct - qy * b * st;
    if (df == 0.0) break;
    const double step = f / df;
    t = std::clamp(t - step, 0.0, M_PI / 2);
    if (std::abs(step) < 1e-14) break;
  }
  return std::hypot(a * std::cos(t) - qx, b * std::sin(t) - qy);
}

double signedGeometricDistance(const Ellipse& e, const Eigen::Vector2d& p) {
  const double c = std::cos(e.angle_rad), s = std::sin(e.angle_rad);
  const Eigen::Vector2d d = p - e.centre_px;
  const double u = (c * d.x() + s * d.y()) / e.semi_major_px, v = (-s * d.x() + c * d.y()) / e.semi_minor_px;
  const double dist = geometricDistance(e, p);
  return u * u + v * v >= 1.0 ? dist : -dist;
}

}  // namespace leo::detect
