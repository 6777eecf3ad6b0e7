#include <gtest/gtest.h>

#include <cmath>

#include "leo/detect/ellipse_overlap.h"

namespace {

using leo::detect::Ellipse;
using leo::detect::ellipseIoU;

Ellipse circle(double x, double y, double r) { return Ellipse{{x, y}, r, r, 0.0}; }

// Two circles of radius r whose centres are d apart overlap in a lens of this area.
double lensArea(double r, double d) { return 2.0 * r * r * std::acos(d / (2.0 * r)) - 0.5 * d * std::sqrt(4.0 * r * r - d * d); }

TEST(EllipseIoU, IdenticalEllipsesOverlapCompletely) {
  const Ellipse e{{120.0, 80.0}, 35.0, 22.0, 0.7};
  EXPECT_NEAR(ellipseIoU(e, e), 1.0, 1e-6);
}

TEST(EllipseIoU, ConcentricCirclesGiveTheRatioOfTheirAreas) {
  EXPECT_NEAR(ellipseIoU(circle(100, 100, 10), circle(100, 100, 20)), 0.25, 1e-4);
}

TEST(EllipseIoU, OffsetCirclesMatchTheLensArea) {
  for (double d : {1.0, 5.0, 12.0, 25.0}) {
    const double r = 15.0, lens = lensArea(r, d);
    const double expected = lens / (2.0 * M_PI * r * r - lens);
    EXPECT_NEAR(ellipseIoU(circle(50, 60, r), circle(50 + d, 60, r)), expected, 2e-4) << "d = " << d;
  }
}

TEST(EllipseIoU, AnEllipseTurnedAQuarterOverlapsItsTwinAsTheAnalyticFormSays) {
  // x²/a² + y²/b² <= 1 and x²/b² + y²/a² <= 1 (a = 2b) share 4ab·atan(b/a): the area of the
  // intersection of two perpendicular ellipses with equal axes.
  const double a = 30.0, b = 15.0;
  const double inter = 4.0 * a * b * std::atan(b / a), uni = 2.0 * M_PI * a * b - inter;
  EXPECT_NEAR(ellipseIoU(Ellipse{{200, 100}, a, b, 0.0}, Ellipse{{200, 100}, a, b, M_PI / 2}), inter / uni, 2e-4);
}

TEST(EllipseIoU, DisjointDegenerateAndNonFiniteEllipsesDoNotOverlap) {
  EXPECT_EQ(ellipseIoU(circle(0, 0, 5), circle(20, 0, 5)), 0.0);
  EXPECT_EQ(ellipseIoU(circle(0, 0, 5), Ellipse{{0, 0}, 5.0, 0.0, 0.0}), 0.0);
  EXPECT_EQ(ellipseIoU(circle(0, 0, 5), Ellipse{{NAN, 0}, 5.0, 5.0, 0.0}), 0.0);
}

TEST(EllipseIoU, IsSymmetricAndDoesNotDependOnWhereInTheImage) {
  const Ellipse a{{10.0, 20.0}, 40.0, 25.0, 0.3}, b{{18.0, 14.0}, 33.0, 30.0, 1.9};
  const double iou = ellipseIoU(a, b);
  EXPECT_GT(iou, 0.3);
  EXPECT_NEAR(ellipseIoU(b, a), iou, 1e-9);
  Ellipse far_a = a, far_b = b;
  far_a.centre_px += Eigen::Vector2d(3000.0, 2000.0);
  far_b.centre_px += Eigen::Vector2d(3000.0, 2000.0);
  EXPECT_NEAR(ellipseIoU(far_a, far_b), iou, 1e-5);
}

}  // namespace
