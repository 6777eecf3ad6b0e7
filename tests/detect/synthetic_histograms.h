#pragma once
// Synthetic event histograms for the ring filter's tests: a ring (an ellipse drawn as event counts)
// among clutter that looks like Mylar creases (straight edges) and sensor noise (speckle).
#include <cmath>
#include <string>

#include "leo/core/rng.h"
#include "leo/detect/conic.h"
#include "leo/detect/ring_filter.h"

namespace leo::detect::testing {

inline TrainingSample syntheticSample(std::uint64_t seed, std::uint64_t index, int w, int h, const std::string& sequence) {
  RandomSequence rng(seed, RngStream::kTest, index);
  TrainingSample s{w, h, std::vector<float>(static_cast<size_t>(w) * h, 0.0f), std::vector<std::uint8_t>(static_cast<size_t>(w) * h, 0), {}, sequence};
  Ellipse e;
  e.centre_px = {rng.uniform(0.35 * w, 0.65 * w), rng.uniform(0.35 * h, 0.65 * h)};
  e.semi_major_px = rng.uniform(0.15, 0.3) * std::min(w, h);
  e.semi_minor_px = e.semi_major_px * rng.uniform(0.55, 1.0);
  e.angle_rad = rng.uniform(0.0, M_PI);
  // Two crease-like straight edges across the image.
  struct Line {
    Eigen::Vector2d p, d;
  };
  Line lines[2];
  for (auto& l : lines) {
    const double a = rng.uniform(0.0, M_PI);
    l = {{rng.uniform(0, w), rng.uniform(0, h)}, {std::cos(a), std::sin(a)}};
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector2d p(x, y);
      const size_t i = static_cast<size_t>(y) * w + x;
      const double d = geometricDistance(e, p);
      double mean = 0.05;  // speckle
      if (d < 1.5) {
        mean += 3.0;
        s.label[i] = 1;
      }
      for (const auto& l : lines) {
        const Eigen::Vector2d r = p - l.p;
        if (std::abs(r.x() * l.d.y() - r.y() * l.d.x()) < 1.0) mean += 2.0;
      }
      s.histogram[i] = static_cast<float>(rng.poisson(mean));
    }
  return s;
}

}  // namespace leo::detect::testing
