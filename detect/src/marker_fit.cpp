#include "leo/detect/marker_fit.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace leo::detect {

double MarkerLayout::symmetryDeg() const {
  // Equal markers evenly spread repeat every 360/n degrees; any other layout only every 360.
  std::array<double, 3> a = angles_deg;
  std::sort(a.begin(), a.end());
  const double step = 360.0 / static_cast<double>(a.size());
  for (size_t i = 0; i < a.size(); ++i)
    if (std::abs(std::remainder(a[i] - a[0] - step * static_cast<double>(i), 360.0)) > 1e-6) return 360.0;
  return step;
}

Eigen::Vector3d rollReferenceAxis(const Eigen::Vector3d& n) {
  Eigen::Vector3d u = Eigen::Vector3d::UnitX() - n * n.x();
  if (u.squaredNorm() < 1e-12) u = Eigen::Vector3d::UnitY() - n * n.y();
  return u.normalized();
}

namespace {

// Summed-area table with a zero row and column in front, for O(1) box sums.
struct BoxSums {
  int w, h;
  std::vector<double> s;
  BoxSums(const std::vector<float>& counts, int width, int height) : w(width), h(height), s(static_cast<size_t>(width + 1) * static_cast<size_t>(height + 1), 0.0) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        at(x + 1, y + 1) = static_cast<double>(counts[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)]) + at(x, y + 1) + at(x + 1, y) - at(x, y);
  }
  double& at(int x, int y) { return s[static_cast<size_t>(y) * static_cast<size_t>(w + 1) + static_cast<size_t>(x)]; }
  double value(int x, int y) const { return s[static_cast<size_t>(y) * static_cast<size_t>(w + 1) + static_cast<size_t>(x)]; }
  // Counts in the square of half-side r around (cx, cy), clipped to the image; -1 when outside it.
  double box(double cx, double cy, int r) const {
    const int x0 = std::max(0, static_cast<int>(std::lround(cx)) - r), x1 = std::min(w, static_cast<int>(std::lround(cx)) + r + 1);
    const int y0 = std::max(0, static_cast<int>(std::lround(cy)) - r), y1 = std::min(h, static_cast<int>(std::lround(cy)) + r + 1);
    if (x0 >= x1 || y0 >= y1) return -1.0;
    return value(x1, y1) - value(x0, y1) - value(x1, y0) + value(x0, y0);
  }
};

}  // namespace

std::optional<MarkerFit> fitMarkers(const std::vector<float>& counts, int w, int h, const render::CameraModel& camera,
                                    const std::array<CirclePose, 2>& poses, const MarkerLayout& layout) {
  const BoxSums sums(counts, w, h);
  const double symmetry = layout.symmetryDeg() * M_PI / 180.0;
  constexpr double kStep = M_PI / 180.0;
  std::optional<MarkerFit> best;
  for (int k = 0; k < 2; ++k) {
    const CirclePose& p = poses[static_cast<size_t>(k)];
    const Eigen::Vector3d n = p.normal_cam.normalized(), u = rollReferenceAxis(n), v = n.cross(u);
    // The search window: about a marker's length in the image at the ring's depth.
    const int r = std::clamp(static_cast<int>(std::lround(0.5 * layout.length_m * camera.fx() / std::max(0.05, p.centre_cam.z()))), 1, 12);
    auto scoreAt = [&](double roll, int& seen) {
      const Eigen::Vector3d x = std::cos(roll) * u + std::sin(roll) * v, y = n.cross(x);
      double score = 0.0;
      seen = 0;
      for (double a_deg : layout.angles_deg) {
        const double a = a_deg * M_PI / 180.0;
        const auto px = camera.projectInFront(p.centre_cam + layout.radius_m * (std::cos(a) * x + std::sin(a) * y));
        if (!px) continue;
        const double b = sums.box(px->x(), px->y(), r);
        if (b < 0.0) continue;
        score += b;
        ++seen;
      }
      return score;
    };
    double best_score = -1.0, best_roll = 0.0;
    constexpr double kLastStepSlack = 1e-9;  // rad: a step landing on `symmetry` by round-off is its first again
    for (double roll = 0.0; roll < symmetry - kLastStepSlack; roll += kStep) {
      int seen = 0;
      const double score = scoreAt(roll, seen);
      if (seen > 0 && score > best_score) best_score = score, best_roll = roll;
    }
    if (best_score < 0.0) continue;
    // Evidence against the background: the same boxes half a symmetry period round, midway between
    // the markers, where the foil and noise are alike but no marker is.
    int seen = 0;
    const double between = scoreAt(best_roll + 0.5 * symmetry, seen);
    MarkerFit f;
    f.pose = k;
    f.roll_rad = best_roll;
    f.contrast = (best_score + 1.0) / (between + 1.0);
    f.x_axis_cam = std::cos(best_roll) * u + std::sin(best_roll) * v;
    if (!best || f.contrast > best->contrast) best = f;
  }
  return best;
}

}  // namespace leo::detect
