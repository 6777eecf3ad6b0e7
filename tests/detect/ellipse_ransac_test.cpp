// Planted-outlier RANSAC tests (COLMAP optim/ransac_test.cc style).
#include "leo/detect/ellipse_ransac.h"

#include <gtest/gtest.h>

#include "leo/core/error.h"
#include "leo/core/rng.h"
#include "option_error.h"

namespace leo::detect {
namespace {

TEST(EllipseRansac, HalfOutliersAndHalfPixelNoise) {
  int good = 0;
  constexpr int kTrials = 1000;
  for (int trial = 0; trial < kTrials; ++trial) {
    RandomSequence rng(100, RngStream::kTest, static_cast<std::uint64_t>(trial));
    Ellipse truth;
    truth.centre_px = {rng.uniform(100, 250), rng.uniform(80, 180)};
    truth.semi_major_px = rng.uniform(30, 80);
    truth.semi_minor_px = truth.semi_major_px * rng.uniform(0.4, 1.0);
    truth.angle_rad = rng.uniform(0, M_PI);
    std::vector<Eigen::Vector2d> pts;
    for (int i = 0; i < 200; ++i)
      pts.push_back(truth.pointAt(rng.uniform(0, 2 * M_PI)) + Eigen::Vector2d(rng.normal(0, 0.5), rng.normal(0, 0.5)));
    for (int i = 0; i < 200; ++i) pts.push_back({rng.uniform(0, 346), rng.uniform(0, 260)});
    RansacEllipseOptions o;
    o.seed = static_cast<std::uint64_t>(trial);
    const auto d = ransacEllipse(pts, o);
    if (!d) continue;
    const bool centre_ok = (d->ellipse.centre_px - truth.centre_px).norm() < 0.2;
    const bool axes_ok = std::abs(d->ellipse.semi_major_px / truth.semi_major_px - 1) < 0.01 &&
                         std::abs(d->ellipse.semi_minor_px / truth.semi_minor_px - 1) < 0.01;
    good += centre_ok && axes_ok;
  }
  EXPECT_GE(good, 990) << good << " of " << kTrials;
}

TEST(EllipseRansac, AnEllipseSupportedAllRoundBeatsALongerOneSidedArc) {
  // The ring seen on 60 % of its circumference (≈ 94 skeleton pixels), and beside it a glint's edge:
  // 110 pixels along 35 % of a larger ellipse. By raw inlier count an ellipse through the arc and a
  // piece of the ring wins; weighted by the share of the perimeter it covers, the ring does. Over
  // many seeds and noise draws.
  int ring_with = 0, ring_without = 0;
  constexpr int kTrials = 50;
  for (int trial = 0; trial < kTrials; ++trial) {
    RandomSequence rng(7, RngStream::kTest, static_cast<std::uint64_t>(trial));
    Ellipse ring, arc;
    ring.centre_px = {120, 110}, ring.semi_major_px = 25, ring.semi_minor_px = 24, ring.angle_rad = 0.3;
    arc.centre_px = {190, 150}, arc.semi_major_px = 60, arc.semi_minor_px = 40, arc.angle_rad = 1.2;
    std::vector<Eigen::Vector2d> pts;
    const auto noise = [&] { return Eigen::Vector2d(rng.normal(0, 0.4), rng.normal(0, 0.4)); };
    for (int i = 0; i < 94; ++i) pts.push_back(ring.pointAt(2 * M_PI * (0.6 * i / 94.0)) + noise());
    for (int i = 0; i < 110; ++i) pts.push_back(arc.pointAt(2 * M_PI * (0.5 + 0.35 * i / 110.0)) + noise());
    RansacEllipseOptions o;
    o.seed = static_cast<std::uint64_t>(trial);
    const auto d = ransacEllipse(pts, o);
    ring_with += d && (d->ellipse.centre_px - ring.centre_px).norm() < 1.0;
    if (d) {
      EXPECT_GT(d->coverage, 0.5) << d->ellipse.centre_px.transpose() << " a " << d->ellipse.semi_major_px << " in " << d->inliers;
    }
    o.coverage_sectors = 0;
    const auto plain = ransacEllipse(pts, o);
    ring_without += plain && (plain->ellipse.centre_px - ring.centre_px).norm() < 1.0;
  }
  EXPECT_GE(ring_with, kTrials - 1);
  EXPECT_LE(ring_without, 2);  // what coverage is for
}

TEST(EllipseRansac, PureClutterGivesNoDetection) {
  int found = 0;
  for (int trial = 0; trial < 100; ++trial) {
    RandomSequence rng(200, RngStream::kTest, static_cast<std::uint64_t>(trial));
    std::vector<Eigen::Vector2d> pts;
    for (int i = 0; i < 300; ++i) pts.push_back({rng.uniform(0, 346), rng.uniform(0, 260)});
    RansacEllipseOptions o;
    o.min_inliers = 60;
    found += ransacEllipse(pts, o).has_value();
  }
  EXPECT_EQ(found, 0);
}

TEST(EllipseRansac, SeededRunsRepeat) {
  RandomSequence rng(5, RngStream::kTest);
  Ellipse e;
  e.centre_px = {170, 120}, e.semi_major_px = 50, e.semi_minor_px = 30, e.angle_rad = 0.3;
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 100; ++i) pts.push_back(e.pointAt(rng.uniform(0, 6.28)) + Eigen::Vector2d(rng.normal(0, 0.5), rng.normal(0, 0.5)));
  for (int i = 0; i < 100; ++i) pts.push_back({rng.uniform(0, 346), rng.uniform(0, 260)});
  const auto a = ransacEllipse(pts, {}), b = ransacEllipse(pts, {});
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->inlier_indices, b->inlier_indices);
  EXPECT_EQ(a->ellipse.centre_px, b->ellipse.centre_px);
}

TEST(EllipseRansac, OptionsCheckNamesTheBadGamma) {
  RansacEllipseOptions o;
  o.min_axis_ratio = 1.5;
  EXPECT_STREQ(leo::testing::optionErrorFrom([&] { o.check(); }).what(), "key 'min_axis_ratio': expected a number in (0, 1], got 1.5");
  o = {};
  o.min_inliers = 3;
  EXPECT_THROW(o.check(), OptionError);
  o = {};
  o.inlier_threshold_px = 0;
  EXPECT_THROW(ransacEllipse({}, o), OptionError);
}

}  // namespace
}  // namespace leo::detect
