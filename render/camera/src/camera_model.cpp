#include "leo/render/camera_model.h"

#include <Eigen/Dense>
#include <cmath>

#include "leo/core/error.h"

namespace leo::render {
namespace {
std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
}  // namespace

void CameraIntrinsics::check() const {
  if (width_px <= 0 || width_px > 100000) throw OptionError("width_px", "an integer in 1..100000", std::to_string(width_px));
  if (height_px <= 0 || height_px > 100000) throw OptionError("height_px", "an integer in 1..100000", std::to_string(height_px));
  // Named by its key, in the key's unit.
  if (!(pixel_pitch_m > 0.0 && pixel_pitch_m < 1e-3))
    throw OptionError("pixel_pitch_um", "a number in (0, 1000)", num(pixel_pitch_m * 1e6));
  if (!(focal_length_mm > 0.0 && focal_length_mm < 1000.0))
    throw OptionError("focal_length_mm", "a number in (0, 1000)", num(focal_length_mm));
  if (!(f_number >= 0.5 && f_number <= 64.0)) throw OptionError("f_number", "a number in [0.5, 64]", num(f_number));
  const auto& d = distortion;
  for (auto [name, v] : {std::pair{"k1", d.k1}, {"k2", d.k2}, {"k3", d.k3}, {"p1", d.p1}, {"p2", d.p2}})
    if (!(std::abs(v) < 10.0)) throw OptionError(std::string("distortion.") + name, "a number in (-10, 10)", num(v));
}

std::vector<std::string> lensPresetNames() { return {"4.5mm", "6mm", "12mm"}; }

CameraIntrinsics davis346WithLens(const std::string& lens) {
  // Focal lengths and f-numbers of the lenses iniVation sells with the DAVIS 346 (user guide).
  CameraIntrinsics c;
  if (lens == "4.5mm") {
    c.focal_length_mm = 4.5, c.f_number = 1.4;
  } else if (lens == "6mm") {
    c.focal_length_mm = 6.0, c.f_number = 1.4;
  } else if (lens == "12mm") {
    c.focal_length_mm = 12.0, c.f_number = 1.4;
  } else {
    throw OptionError("lens", "one of 4.5mm, 6mm, 12mm", lens);
  }
  return c;
}

CameraModel::CameraModel(const CameraIntrinsics& intrinsics) : intrinsics_(intrinsics) {
  intrinsics_.check();
  fx_ = fy_ = intrinsics_.focalLengthPx();
  const Eigen::Vector2d centre(0.5 * (intrinsics_.width_px - 1), 0.5 * (intrinsics_.height_px - 1));
  const Eigen::Vector2d pp = intrinsics_.principal_point_px.value_or(centre);
  cx_ = pp.x();
  cy_ = pp.y();
}

Eigen::Matrix3d CameraModel::K() const {
  Eigen::Matrix3d k;
  k << fx_, 0.0, cx_, 0.0, fy_, cy_, 0.0, 0.0, 1.0;
  return k;
}

Eigen::Vector2d CameraModel::distort(const Eigen::Vector2d& xn) const {
  const Distortion& d = intrinsics_.distortion;
  const double x = xn.x(), y = xn.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
  return {x * radial + 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x), y * radial + d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y};
}

Eigen::Vector2d CameraModel::undistort(const Eigen::Vector2d& xd) const {
  if (!hasDistortion()) return xd;
  const Distortion& d = intrinsics_.distortion;
  Eigen::Vector2d x = xd;
  for (int iter = 0; iter < 50; ++iter) {
    const Eigen::Vector2d residual = distort(x) - xd;
    if (residual.norm() < 1e-15) break;
    // Analytic Jacobian of distort() at x.
    const double u = x.x(), v = x.y(), r2 = u * u + v * v;
    const double radial = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
    const double dradial_dr2 = d.k1 + r2 * (2.0 * d.k2 + 3.0 * r2 * d.k3);
    // J is symmetric and, for any lens a camera calibrates to, near the identity: Cramer's rule
    // solves it (a pivoting LU was a tenth of the camera rays' cost).
    const double j00 = radial + 2.0 * u * u * dradial_dr2 + 2.0 * d.p1 * v + 6.0 * d.p2 * u;
    const double j01 = 2.0 * u * v * dradial_dr2 + 2.0 * d.p1 * u + 2.0 * d.p2 * v;
    const double j11 = radial + 2.0 * v * v * dradial_dr2 + 6.0 * d.p1 * v + 2.0 * d.p2 * u;
    const double inv_det = 1.0 / (j00 * j11 - j01 * j01);
    x -= inv_det * Eigen::Vector2d(j11 * residual.x() - j01 * residual.y(), j00 * residual.y() - j01 * residual.x());
  }
  return x;
}

Eigen::Vector2d CameraModel::project(const Eigen::Vector3d& p_cam) const {
  const Eigen::Vector2d xd = distort(p_cam.head<2>() / p_cam.z());
  return {fx_ * xd.x() + cx_, fy_ * xd.y() + cy_};
}

std::optional<Eigen::Vector2d> CameraModel::projectInFront(const Eigen::Vector3d& p_cam) const {
  if (!(p_cam.z() > 0.0)) return std::nullopt;
  return project(p_cam);
}

Eigen::Vector2d CameraModel::projectPinhole(const Eigen::Vector3d& p_cam) const {
  return {fx_ * p_cam.x() / p_cam.z() + cx_, fy_ * p_cam.y() / p_cam.z() + cy_};
}

Eigen::Vector3d CameraModel::rayDirection(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d xn = undistort({(pixel.x() - cx_) / fx_, (pixel.y() - cy_) / fy_});
  return Eigen::Vector3d(xn.x(), xn.y(), 1.0).normalized();
}

Eigen::Vector3d CameraModel::unproject(const Eigen::Vector2d& pixel, double z_m) const {
  const Eigen::Vector2d xn = undistort({(pixel.x() - cx_) / fx_, (pixel.y() - cy_) / fy_});
  return {xn.x() * z_m, xn.y() * z_m, z_m};
}

Eigen::Vector2d CameraModel::undistortPixel(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d xn = undistort({(pixel.x() - cx_) / fx_, (pixel.y() - cy_) / fy_});
  return {fx_ * xn.x() + cx_, fy_ * xn.y() + cy_};
}

Eigen::Vector2d CameraModel::distortPixel(const Eigen::Vector2d& pinhole_pixel) const {
  const Eigen::Vector2d xd = distort({(pinhole_pixel.x() - cx_) / fx_, (pinhole_pixel.y() - cy_) / fy_});
  return {fx_ * xd.x() + cx_, fy_ * xd.y() + cy_};
}

}  // namespace leo::render
