#include "leo/detect/ellipse_overlap.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <vector>

namespace leo::detect {
namespace {

constexpr int kPolygonSides = 256;

// Coordinates are taken relative to `origin` so that the polygon clipping (in float) keeps its
// precision for ellipses far from the image origin.
std::vector<cv::Point2f> polygonOf(const Ellipse& e, const Eigen::Vector2d& origin) {
  std::vector<cv::Point2f> poly;
  poly.reserve(kPolygonSides);
  for (const Eigen::Vector2d& p : e.sample(kPolygonSides))
    poly.emplace_back(static_cast<float>(p.x() - origin.x()), static_cast<float>(p.y() - origin.y()));
  return poly;
}

double polygonArea(const std::vector<cv::Point2f>& poly) { return poly.size() < 3 ? 0.0 : std::abs(cv::contourArea(poly)); }

}  // namespace

double ellipseIoU(const Ellipse& a, const Ellipse& b) {
  const bool finite = a.centre_px.allFinite() && b.centre_px.allFinite() &&
                      std::isfinite(a.semi_major_px * a.semi_minor_px * b.semi_major_px * b.semi_minor_px);
  if (!finite || !(a.semi_major_px > 0.0 && a.semi_minor_px > 0.0 && b.semi_major_px > 0.0 && b.semi_minor_px > 0.0)) return 0.0;
  // Far apart: no overlap, and no clipping needed.
  if ((a.centre_px - b.centre_px).norm() >= std::max(a.semi_major_px, a.semi_minor_px) + std::max(b.semi_major_px, b.semi_minor_px))
    return 0.0;
  const Eigen::Vector2d origin = 0.5 * (a.centre_px + b.centre_px);
  const std::vector<cv::Point2f> pa = polygonOf(a, origin), pb = polygonOf(b, origin);
  std::vector<cv::Point2f> both;
  const double inter = static_cast<double>(cv::intersectConvexConvex(pa, pb, both, true));
  const double area_a = polygonArea(pa), area_b = polygonArea(pb);
  const double uni = area_a + area_b - std::max(0.0, inter);
  return uni > 0.0 ? std::clamp(std::max(0.0, inter) / uni, 0.0, 1.0) : 0.0;
}

}  // namespace leo::detect
