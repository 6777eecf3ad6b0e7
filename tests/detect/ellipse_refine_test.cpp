// The refinement on the filter's output against synthetic probability images with a known ring.
#include "leo/detect/ellipse_refine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "leo/core/error.h"
#include "option_error.h"

namespace leo::detect {
namespace {

constexpr int kW = 160, kH = 120;

// A ring band (Gaussian across the curve, σ 1.2 px, peak 0.8) and a fainter straight band (peak 0.6)
// crossing the ring's left side, as a sweeping glint edge gives the filter. (Where the filter
// rates the glint above the ring, the refinement follows the glint too: the filter is the limit.)
std::vector<float> ringWithGlint(const Ellipse& ring, bool glint) {
  std::vector<float> p(static_cast<size_t>(kW) * kH, 0.0f);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const double d = geometricDistance(ring, Eigen::Vector2d(x, y));
      double v = 0.8 * std::exp(-0.5 * d * d / (1.2 * 1.2));
      if (glint) v = std::max(v, 0.6 * std::exp(-0.5 * std::pow((x - (ring.centre_px.x() - 0.55 * ring.semi_minor_px)) / 1.5, 2)));
      p[static_cast<size_t>(y) * kW + static_cast<size_t>(x)] = static_cast<float>(v);
    }
  return p;
}

Ellipse ellipse(double cx, double cy, double a, double b, double angle_deg) {
  Ellipse e;
  e.centre_px = {cx, cy};
  e.semi_major_px = a, e.semi_minor_px = b, e.angle_rad = angle_deg * M_PI / 180.0;
  return e;
}

TEST(EllipseRefine, PullsAWanderingRansacEllipseOntoTheRingsRidge) {
  // RANSAC on a skeleton that wanders by a pixel or two: centre 2 px off, axes 8 % off, angle off.
  const Ellipse ring = ellipse(80.3, 60.6, 26.0, 22.5, 30.0);
  const std::vector<float> p = ringWithGlint(ring, true);
  ProbabilityImage image{&p, kW, kH, {}};
  const Ellipse start = ellipse(81.8, 59.3, 24.0, 24.0, 80.0);
  const RefinedEllipse r = refineEllipseOnProbability(image, start, EllipseRefineOptions{});
  EXPECT_GT(r.support, r.start_support);
  EXPECT_LT((r.ellipse.centre_px - ring.centre_px).norm(), 0.3);
  EXPECT_NEAR(r.ellipse.semi_major_px, ring.semi_major_px, 0.3);
  EXPECT_NEAR(r.ellipse.semi_minor_px, ring.semi_minor_px, 0.3);
  EXPECT_NEAR(r.ellipse.angle_rad, ring.angle_rad, 0.05);
}

TEST(EllipseRefine, KeepsAnEllipseAlreadyOnTheRingAndNeverLosesSupport) {
  const Ellipse ring = ellipse(70.0, 58.0, 30.0, 18.0, 120.0);
  const std::vector<float> p = ringWithGlint(ring, false);
  ProbabilityImage image{&p, kW, kH, {}};
  const RefinedEllipse r = refineEllipseOnProbability(image, ring, EllipseRefineOptions{});
  EXPECT_GE(r.support, r.start_support);
  EXPECT_LT((r.ellipse.centre_px - ring.centre_px).norm(), 0.2);
  EXPECT_NEAR(r.ellipse.semi_major_px, 30.0, 0.2);
  EXPECT_NEAR(r.ellipse.semi_minor_px, 18.0, 0.2);
  // An empty image gives no support anywhere: the start comes back unchanged.
  const std::vector<float> empty(p.size(), 0.0f);
  ProbabilityImage none{&empty, kW, kH, {}};
  const RefinedEllipse same = refineEllipseOnProbability(none, ring, EllipseRefineOptions{});
  EXPECT_EQ(same.ellipse.centre_px, ring.centre_px);
  EXPECT_EQ(same.support, 0.0);
}

TEST(EllipseRefine, MapsThroughTheImageTransform) {
  // The ellipse lives in undistorted coordinates, the probability in a crop: a shift of (−20, −10).
  const Ellipse ring = ellipse(100.0, 70.0, 22.0, 21.0, 0.0);
  const std::vector<float> p = ringWithGlint(ellipse(80.0, 60.0, 22.0, 21.0, 0.0), false);
  ProbabilityImage image{&p, kW, kH, [](const Eigen::Vector2d& q) -> Eigen::Vector2d { return q - Eigen::Vector2d(20.0, 10.0); }};
  const RefinedEllipse r = refineEllipseOnProbability(image, ellipse(101.5, 69.0, 21.0, 20.0, 0.0), EllipseRefineOptions{});
  EXPECT_LT((r.ellipse.centre_px - ring.centre_px).norm(), 0.3);
}

TEST(EllipseRefine, BadOptionsAreNamed) {
  EllipseRefineOptions o;
  o.perimeter_samples = 3;
  EXPECT_EQ(leo::testing::optionErrorFrom([&] { o.check(); }).field(), "perimeter_samples");
  o = {};
  o.max_axis_change = 1.5;
  EXPECT_THROW(o.check(), OptionError);
  o = {};
  o.initial_step_px = 0.0;
  EXPECT_THROW(o.check(), OptionError);
}

}  // namespace
}  // namespace leo::detect
