#pragma once
// RANSAC ellipse detection on skeleton pixels (seed paper, Algorithm 1, step 4), made robust:
// coordinates are normalised (centroid, scale) so the 5-point linear solve with F = 1 is well
// conditioned; non-ellipses, thin ellipses (axis ratio below γ_A) and implausible sizes are rejected;
// inliers are counted by Sampson distance (first-order geometric, in pixels), not the algebraic
// residual; the best model is refitted on its inliers by direct least squares and locally refined
// (refit ↔ re-select inliers until stable). Seeded, so a run is reproducible.
#include <cstdint>
#include <optional>
#include <vector>

#include "leo/detect/conic.h"

namespace leo::detect {

struct RansacEllipseOptions {
  int max_iterations = 2000;
  double confidence = 0.999;         // adaptive stop: enough iterations to draw one clean sample
  double inlier_threshold_px = 1.5;  // Sampson distance
  int min_inliers = 30;              // γ_I
  double min_inlier_fraction = 0.0;  // of all points, on top of min_inliers
  double min_axis_ratio = 0.15;      // γ_A: minor / major
  double min_semi_minor_px = 3.0, max_semi_major_px = 400.0;
  int refinement_rounds = 5;
  // Hypotheses are ranked by inliers × coverage², coverage being the fraction of this many equal
  // sectors of eccentric angle that hold an inlier: an ellipse drawn through one arc of the ring and
  // a glint's edge beside it, supported on under half its length, loses to the ring seen most of
  // the way round even with more inliers. 0: rank by inlier count alone.
  int coverage_sectors = 24;
  std::uint64_t seed = 1;  // the scenario's seed, not a key of its own
  void check() const;      // throws OptionError naming the field

  template <class Archive>
  void visit(Archive& a) {
    a("max_iterations", max_iterations, "hypotheses drawn at most per window");
    a("confidence", confidence, "adaptive stop: enough hypotheses to draw one clean sample with this probability");
    a("inlier_threshold_px", inlier_threshold_px, "Sampson distance of an inlier");
    a("min_inliers", min_inliers, "γ_I: fewer inliers and the ellipse is refused");
    a("min_inlier_fraction", min_inlier_fraction, "of all skeleton points, on top of `min_inliers`");
    a("min_axis_ratio", min_axis_ratio, "γ_A: minor / major axis (the bench sets 0.45)");
    a("min_semi_minor_px", min_semi_minor_px, "smallest semi-minor axis");
    a("max_semi_major_px", max_semi_major_px, "largest semi-major axis");
    a("refinement_rounds", refinement_rounds, "least-squares refits on the best hypothesis's inliers");
    a("coverage_sectors", coverage_sectors,
      "hypotheses ranked by inliers × the squared share of this many perimeter sectors holding an inlier (0: by inliers alone)");
  }
};

struct EllipseDetection {
  Ellipse ellipse;
  Conic conic;
  int inliers = 0;
  double coverage = 1.0;  // fraction of the sectors holding an inlier (1 when not measured)
  int iterations = 0;
  std::vector<int> inlier_indices;
};

std::optional<EllipseDetection> ransacEllipse(const std::vector<Eigen::Vector2d>& points, const RansacEllipseOptions& options);

}  // namespace leo::detect
