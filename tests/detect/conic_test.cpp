#include "leo/detect/conic.h"

#include <gtest/gtest.h>

#include <cmath>

#include "leo/core/rng.h"
#include "leo/detect/ellipse_fit.h"

namespace leo::detect {
namespace {

Ellipse someEllipse() {
  Ellipse e;
  e.centre_px = {160.3, 121.7};
  e.semi_major_px = 61.2;
  e.semi_minor_px = 37.9;
  e.angle_rad = 0.61;
  return e;
}

void expectSameEllipse(const Ellipse& a, const Ellipse& b, double tol) {
  EXPECT_NEAR(a.centre_px.x(), b.centre_px.x(), tol);
  EXPECT_NEAR(a.centre_px.y(), b.centre_px.y(), tol);
  EXPECT_NEAR(a.semi_major_px, b.semi_major_px, tol);
  EXPECT_NEAR(a.semi_minor_px, b.semi_minor_px, tol);
  EXPECT_NEAR(a.angle_rad, b.angle_rad, tol);
}

TEST(Conic, EllipseConicRoundTrip) {
  const Ellipse e = someEllipse();
  const auto back = ellipseFromConic(conicFromEllipse(e));
  ASSERT_TRUE(back);
  expectSameEllipse(*back, e, 1e-9);
  for (const auto& p : e.sample(100)) EXPECT_LT(sampsonDistance(conicFromEllipse(e), p), 1e-9);
}

TEST(Conic, RejectsHyperbolasAndImaginaryConics) {
  EXPECT_FALSE(ellipseFromConic(conicFromCoefficients(1, 0, -1, 0, 0, -1)));  // x² - y² = 1
  EXPECT_FALSE(ellipseFromConic(conicFromCoefficients(1, 0, 1, 0, 0, 1)));    // x² + y² = -1
  EXPECT_FALSE(ellipseFromConic(conicFromCoefficients(0, 0, 1, 1, 0, 0)));    // parabola
}

TEST(Conic, GeometricDistanceIsExactForAxisPoints) {
  Ellipse e = someEllipse();
  e.angle_rad = 0.0;
  EXPECT_NEAR(geometricDistance(e, e.centre_px + Eigen::Vector2d(e.semi_major_px + 3.0, 0)), 3.0, 1e-9);
  EXPECT_NEAR(geometricDistance(e, e.centre_px + Eigen::Vector2d(0, e.semi_minor_px - 2.0)), 2.0, 1e-9);
  EXPECT_NEAR(geometricDistance(someEllipse(), someEllipse().pointAt(1.3)), 0.0, 1e-9);
}

TEST(EllipseFit, RecoversNoiselessEllipseExactly) {
  const Ellipse e = someEllipse();
  const auto fit = fitEllipse(e.sample(50));
  ASSERT_TRUE(fit);
  expectSameEllipse(*fit, e, 1e-8);
}

TEST(EllipseFit, NoisyFitIsUnbiasedToSubpixel) {
  const Ellipse e = someEllipse();
  RandomSequence rng(9, RngStream::kTest);
  std::vector<Eigen::Vector2d> pts;
  for (const auto& p : e.sample(400)) pts.push_back(p + Eigen::Vector2d(rng.normal(0, 0.5), rng.normal(0, 0.5)));
  const auto fit = fitEllipse(pts);
  ASSERT_TRUE(fit);
  EXPECT_LT((fit->centre_px - e.centre_px).norm(), 0.1);
  EXPECT_NEAR(fit->semi_major_px / e.semi_major_px, 1.0, 0.01);
}

TEST(EllipseFit, TooFewPointsGiveNothing) { EXPECT_FALSE(fitEllipse(someEllipse().sample(5))); }

}  // namespace
}  // namespace leo::detect
