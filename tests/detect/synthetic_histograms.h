#pragma once
// Synthetic event histograms for the ring filter's tests: a ring (an ellipse drawn as event counts)
// among clutter that looks like Mylar creases (straight edges) and sensor noise (speckle).
#include <cmath>
#include <string>
#include <vector>

#include "leo/core/rng.h"
#include "leo/detect/conic.h"
#include "leo/detect/ring_filter.h"

namespace leo::detect::testing {

inline TrainingSample syntheticSample(std::uint64_t seed, std::uint64_t index, int w, int h, const std::string& sequence) {
  RandomSequence rng(seed, RngStream::kTest, index);
  TrainingSample s{
      w, h, std::vector<float>(static_cast<size_t>(w) * h, 0.0f), std::vector<std::uint8_t>(static_cast<size_t>(w) * h, 0), {}, sequence};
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

// The same with three markers: 3 × 3 px blobs of events 120° apart on a circle 1.35 semi-major axes
// from the ring's centre, and their label.
inline TrainingSample syntheticSampleWithMarkers(std::uint64_t seed, std::uint64_t index, int w, int h, const std::string& sequence) {
  TrainingSample s = syntheticSample(seed, index, w, h, sequence);
  RandomSequence rng(seed, RngStream::kTest, index);
  const Eigen::Vector2d c(rng.uniform(0.35 * w, 0.65 * w), rng.uniform(0.35 * h, 0.65 * h));  // syntheticSample's first draws
  const double a = rng.uniform(0.15, 0.3) * std::min(w, h);
  s.marker_label.assign(static_cast<size_t>(w) * h, 0);
  RandomSequence counts(seed, RngStream::kTest, index, 1);
  const double roll = counts.uniform(0.0, 2.0 * M_PI);
  for (int m = 0; m < 3; ++m) {
    const double phi = roll + m * 2.0 * M_PI / 3.0;
    const int mx = static_cast<int>(std::lround(c.x() + 1.35 * a * std::cos(phi))),
              my = static_cast<int>(std::lround(c.y() + 1.35 * a * std::sin(phi)));
    for (int y = my - 1; y <= my + 1; ++y)
      for (int x = mx - 1; x <= mx + 1; ++x) {
        if (x < 0 || y < 0 || x >= w || y >= h) continue;
        const size_t i = static_cast<size_t>(y) * w + x;
        s.marker_label[i] = 1;
        s.histogram[i] += static_cast<float>(counts.poisson(3.0));
      }
  }
  return s;
}

// sequences × per_sequence 64 × 48 samples, sequence q named prefix + q (the split is by sequence).
inline std::vector<TrainingSample> syntheticSet(std::uint64_t seed, int sequences, int per_sequence, bool markers = false,
                                                const std::string& prefix = "seq") {
  std::vector<TrainingSample> set;
  for (int q = 0; q < sequences; ++q)
    for (int k = 0; k < per_sequence; ++k) {
      const auto index = static_cast<std::uint64_t>(q * per_sequence + k);
      const std::string name = prefix + std::to_string(q);
      set.push_back(markers ? syntheticSampleWithMarkers(seed, index, 64, 48, name) : syntheticSample(seed, index, 64, 48, name));
    }
  return set;
}

}  // namespace leo::detect::testing
