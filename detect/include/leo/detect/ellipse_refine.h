#pragma once
// Refines RANSAC's ellipse on the ring filter's output itself rather than on its skeleton. RANSAC
// sees a one-pixel skeleton of a blurry probability band, which wanders by a pixel or two and breaks
// where the band is thick or crossed by a glint's edge; the ellipse that follows the band's ridge all
// the way round is better found by maximising the mean probability along the whole perimeter
// (Nelder–Mead, OpenCV's DownhillSolver), starting from RANSAC's ellipse and kept near it. The mean
// over the whole perimeter, not a sum of supporting points, is what rewards a closed ring over an
// arc joined to clutter.
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "leo/detect/conic.h"

namespace leo::detect {

struct EllipseRefineOptions {
  bool enabled = true;
  int perimeter_samples = 96;
  double blur_sigma_px = 1.0;     // smooths the probability so the objective has a usable slope
  double max_axis_change = 0.25;  // the refined axes stay within this fraction of the start's
  double max_centre_shift_px = 6.0;
  double initial_step_px = 1.0;  // the simplex's first steps in centre and axes
  // Absolute bounds on the axes besides max_axis_change (the pipeline passes RANSAC's, which carry
  // the tracking gate).
  double min_semi_minor_px = 1.0, max_semi_major_px = std::numeric_limits<double>::infinity();
  // A detection whose refined support is below this is dropped: on the shipped runs the ring's
  // windows score 0.39–0.66 where the ellipse is right, the port-less mock-up's false rings
  // 0.24–0.34 and the ellipses drawn through clutter 0.07–0.28.
  double min_support = 0.35;
  void check() const;  // throws OptionError naming the field

  // The axis bounds are RANSAC's, passed by the pipeline: not keys of their own.
  template <class Archive>
  void visit(Archive& a) {
    a("enabled", enabled, "move RANSAC's ellipse onto the ridge of the filter's output");
    a("perimeter_samples", perimeter_samples, "points along the ellipse where the probability is read");
    a("blur_sigma_px", blur_sigma_px, "smoothing of the probability, so that the objective has a slope");
    a("max_axis_change", max_axis_change, "the refined axes stay within this fraction of RANSAC's");
    a("max_centre_shift_px", max_centre_shift_px, "the refined centre stays within this of RANSAC's");
    a("initial_step_px", initial_step_px, "the simplex's first steps in centre and axes");
    a("min_support", min_support, "a detection whose mean probability along its ellipse is lower is dropped");
  }
};

// A probability image and how to look up a point of the ellipse's (undistorted) plane in it.
struct ProbabilityImage {
  const std::vector<float>* values = nullptr;
  int width = 0, height = 0;
  // Ellipse-plane point → image pixel (distortion and crop offset); identity when empty.
  std::function<Eigen::Vector2d(const Eigen::Vector2d&)> to_image;
};

struct RefinedEllipse {
  Ellipse ellipse;
  double start_support = 0.0, support = 0.0;  // mean blurred probability along the perimeter
};

// The refined ellipse (never with less support than the start's).
RefinedEllipse refineEllipseOnProbability(const ProbabilityImage& image, const Ellipse& start, const EllipseRefineOptions& options);

}  // namespace leo::detect
