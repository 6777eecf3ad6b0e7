#pragma once
// A float image read between pixel centres: the marker fit reads the event counts this way along
// the markers' outlines, the ellipse refinement the filter's blurred output along the ellipse.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <optional>

namespace leo::detect {

// The bilinear value at p of a row-major w × h image; nullopt unless p's 2 × 2 pixels are all in it.
inline std::optional<double> bilinearAt(const float* values, int w, int h, const Eigen::Vector2d& p) {
  const double fx = std::floor(p.x()), fy = std::floor(p.y());
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  if (x0 < 0 || y0 < 0 || x0 + 1 >= w || y0 + 1 >= h) return std::nullopt;
  const double tx = p.x() - fx, ty = p.y() - fy;
  const float* r0 = values + static_cast<size_t>(y0) * static_cast<size_t>(w);
  const float* r1 = r0 + w;
  const double p00 = r0[x0], p01 = r0[x0 + 1], p10 = r1[x0], p11 = r1[x0 + 1];
  return (1 - ty) * ((1 - tx) * p00 + tx * p01) + ty * ((1 - tx) * p10 + tx * p11);
}

}  // namespace leo::detect
