#include "leo/sim/truth/ring_truth.h"

#include <algorithm>
#include <cmath>

#include "leo/detect/ellipse_fit.h"

namespace leo::sim {
namespace {

constexpr int kCurveSamples = 720;  // 0.5° steps: sub-0.01 px chords at the sizes a DAVIS sees

std::vector<Eigen::Vector3d> circlePointsCam(const Eigen::Isometry3d& cam_from_ring, double radius_m, int count) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * M_PI * i / count;
    points.push_back(cam_from_ring * Eigen::Vector3d(radius_m * std::cos(a), radius_m * std::sin(a), 0.0));
  }
  return points;
}

}  // namespace

detect::Conic circleImageConic(const Eigen::Matrix3d& K, const Eigen::Isometry3d& cam_from_ring, double radius_m) {
  Eigen::Matrix3d H;
  H.col(0) = cam_from_ring.linear().col(0);
  H.col(1) = cam_from_ring.linear().col(1);
  H.col(2) = cam_from_ring.translation();
  H = K * H;
  const Eigen::Matrix3d Hinv = H.inverse();
  const Eigen::Vector3d q(1.0, 1.0, -radius_m * radius_m);
  detect::Conic c = Hinv.transpose() * q.asDiagonal() * Hinv;
  return c / c.norm();
}

RingTruth computeRingTruth(const render::CameraModel& camera, const Eigen::Isometry3d& cam_from_ring, const DockingPortGeometry& port) {
  RingTruth truth;
  truth.cam_from_ring = cam_from_ring;
  const Eigen::Vector3d t = cam_from_ring.translation();
  const Eigen::Vector3d normal_cam = cam_from_ring.linear().col(2);
  truth.facing = normal_cam.dot(-t) > 0.0;

  const auto points = circlePointsCam(cam_from_ring, port.ring_radius_m, kCurveSamples);
  truth.in_front = std::all_of(points.begin(), points.end(), [](const Eigen::Vector3d& p) { return p.z() > 0.0; });
  int inside = 0;
  std::vector<Eigen::Vector2d> projected;
  for (const auto& p : points) {
    if (p.z() <= 0.0) continue;
    const Eigen::Vector2d px = camera.project(p);
    projected.push_back(px);
    inside += camera.inImage(px) ? 1 : 0;
  }
  truth.fraction_in_image = static_cast<double>(inside) / kCurveSamples;
  truth.visible = port.present && truth.in_front && truth.facing && truth.fraction_in_image >= 0.5;
  if (t.z() > 0.0) truth.centre_px = camera.project(t);

  if (!truth.in_front || !port.present) return truth;
  if (!camera.hasDistortion()) {
    if (const auto e = detect::ellipseFromConic(circleImageConic(camera.K(), cam_from_ring, port.ring_radius_m))) {
      truth.ellipse = *e;
      truth.ellipse_valid = truth.ellipse_exact = true;
    }
  } else if (const auto e = detect::fitEllipse(projected)) {
    truth.ellipse = *e;
    truth.ellipse_valid = true;
  }
  return truth;
}

// Labels are rasterised here rather than with cv::polylines / cv::fillPoly: OpenCV's thick lines come
// out about two pixels wider than asked (round caps on every short segment) and fillPoly adds the
// boundary pixels, which for a 12 × 6 px marker is a 25 % error. The rule here is exact and stated:
// a pixel is on when its centre lies within thickness/2 of the curve, or inside the marker.
namespace {

void stampCapsule(cv::Mat& label, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius) {
  const int u0 = std::max(0, static_cast<int>(std::floor(std::min(a.x(), b.x()) - radius)));
  const int u1 = std::min(label.cols - 1, static_cast<int>(std::ceil(std::max(a.x(), b.x()) + radius)));
  const int v0 = std::max(0, static_cast<int>(std::floor(std::min(a.y(), b.y()) - radius)));
  const int v1 = std::min(label.rows - 1, static_cast<int>(std::ceil(std::max(a.y(), b.y()) + radius)));
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) {
      const Eigen::Vector2d p(u, v);
      const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      if ((p - (a + s * ab)).squaredNorm() <= radius * radius) label.at<uchar>(v, u) = 255;
    }
}

void fillConvexQuad(cv::Mat& label, const std::array<Eigen::Vector2d, 4>& quad) {
  double umin = quad[0].x(), umax = umin, vmin = quad[0].y(), vmax = vmin;
  for (const auto& q : quad)
    umin = std::min(umin, q.x()), umax = std::max(umax, q.x()), vmin = std::min(vmin, q.y()), vmax = std::max(vmax, q.y());
  // Orientation-independent inside test: the centre is on the same side of all four edges.
  for (int v = std::max(0, static_cast<int>(std::ceil(vmin))); v <= std::min(label.rows - 1, static_cast<int>(std::floor(vmax))); ++v)
    for (int u = std::max(0, static_cast<int>(std::ceil(umin))); u <= std::min(label.cols - 1, static_cast<int>(std::floor(umax))); ++u) {
      int positive = 0, negative = 0;
      for (int i = 0; i < 4; ++i) {
        const Eigen::Vector2d e = quad[static_cast<size_t>((i + 1) % 4)] - quad[static_cast<size_t>(i)];
        const Eigen::Vector2d d = Eigen::Vector2d(u, v) - quad[static_cast<size_t>(i)];
        const double cross = e.x() * d.y() - e.y() * d.x();
        positive += cross >= 0.0, negative += cross <= 0.0;
      }
      if (positive == 4 || negative == 4) label.at<uchar>(v, u) = 255;
    }
}

}  // namespace

cv::Mat drawRingLabel(const render::CameraModel& camera, const Eigen::Isometry3d& cam_from_ring, const DockingPortGeometry& port,
                      int thickness_px) {
  cv::Mat label = cv::Mat::zeros(camera.height(), camera.width(), CV_8U);
  if (!port.present) return label;
  const auto points = circlePointsCam(cam_from_ring, port.ring_radius_m, kCurveSamples);
  const double radius = 0.5 * thickness_px;
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& p = points[i];
    const Eigen::Vector3d& q = points[(i + 1) % points.size()];
    // Segments that reach behind the camera are skipped, so a ring crossing the image plane still
    // labels the part that is seen.
    if (p.z() <= 1e-6 || q.z() <= 1e-6) continue;
    stampCapsule(label, camera.project(p), camera.project(q), radius);
  }
  return label;
}

cv::Mat drawMarkerLabel(const render::CameraModel& camera, const Eigen::Isometry3d& cam_from_ring, const DockingPortGeometry& port) {
  cv::Mat label = cv::Mat::zeros(camera.height(), camera.width(), CV_8U);
  if (!port.present) return label;
  for (int i = 0; i < 3; ++i) {
    std::array<Eigen::Vector2d, 4> quad;
    bool in_front = true;
    const auto corners = port.markerCorners(i);
    for (size_t k = 0; k < 4; ++k) {
      const Eigen::Vector3d p = cam_from_ring * corners[k];
      in_front = in_front && p.z() > 1e-6;
      if (in_front) quad[k] = camera.project(p);
    }
    if (in_front) fillConvexQuad(label, quad);
  }
  return label;
}

}  // namespace leo::sim
