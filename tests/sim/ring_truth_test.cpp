#include "leo/sim/truth/ring_truth.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <cmath>

#include "leo/core/rng.h"
#include "leo/sim/robot/trajectory_spec.h"

namespace leo::sim {
namespace {

render::CameraModel davis() { return render::CameraModel(render::davis346WithLens("4.5mm")); }

TEST(RingTruth, AnalyticConicPassesThroughProjectedCirclePoints) {
  const render::CameraModel cam = davis();
  DockingPortGeometry port;
  RandomSequence rng(21, RngStream::kTest);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d centre(rng.uniform(-0.15, 0.15), rng.uniform(-0.1, 0.1), rng.uniform(0.4, 1.2));
    const Eigen::Isometry3d cam_from_ring = ringPoseInCamera(centre, rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    const RingTruth truth = computeRingTruth(cam, cam_from_ring, port);
    ASSERT_TRUE(truth.ellipse_valid && truth.ellipse_exact);
    double worst = 0.0;
    for (int i = 0; i < 1000; ++i) {
      const double a = 2 * M_PI * i / 1000.0;
      const Eigen::Vector3d p = cam_from_ring * Eigen::Vector3d(port.ring_radius_m * std::cos(a), port.ring_radius_m * std::sin(a), 0);
      worst = std::max(worst, detect::geometricDistance(truth.ellipse, cam.project(p)));
    }
    EXPECT_LT(worst, 1e-6) << "trial " << trial;
  }
}

TEST(RingTruth, EllipseCentreAndProjectedCentreDifferAsExpected) {
  // REFERENCE.md: f = 243 px, R = 0.10 m, 0.4 m away, tilted 45° about the camera's x axis.
  // Independently: by symmetry the ellipse's v-extremes are the images of the ring points at
  // ±R along the tilted direction, and its centre is their midpoint.
  const render::CameraModel cam = davis();
  const double R = 0.10, Z = 0.4, tilt = M_PI / 4, f = cam.fy();
  const Eigen::Isometry3d cam_from_ring = ringPoseInCamera({0, 0, Z}, 0.0, tilt);
  const RingTruth truth = computeRingTruth(cam, cam_from_ring, DockingPortGeometry{});
  const double v_near = f * R * std::cos(tilt) / (Z - R * std::sin(tilt));
  const double v_far = -f * R * std::cos(tilt) / (Z + R * std::sin(tilt));
  const Eigen::Vector3d p_plus = cam_from_ring * Eigen::Vector3d(0, R, 0);
  const double expected_offset = 0.5 * (v_near + v_far) * (p_plus.y() > 0 ? 1.0 : -1.0);
  EXPECT_NEAR((truth.centre_px - cam.principalPoint()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(truth.ellipse.centre_px.y() - truth.centre_px.y(), expected_offset, 1e-9);
  EXPECT_NEAR(std::abs(expected_offset), 7.8, 0.05);
  EXPECT_NEAR(truth.ellipse.centre_px.x(), truth.centre_px.x(), 1e-9);
}

TEST(RingTruth, DistortedCameraReportsAFitNotAConic) {
  render::CameraIntrinsics c = render::davis346WithLens("4.5mm");
  c.distortion.k1 = -0.3;
  const render::CameraModel cam(c);
  const Eigen::Isometry3d cam_from_ring = ringPoseInCamera({0.05, 0.02, 0.6}, 0.3, 0.2);
  const RingTruth truth = computeRingTruth(cam, cam_from_ring, DockingPortGeometry{});
  EXPECT_TRUE(truth.ellipse_valid);
  EXPECT_FALSE(truth.ellipse_exact);
  for (int i = 0; i < 36; ++i) {
    const double a = 2 * M_PI * i / 36;
    const Eigen::Vector2d px = cam.project(cam_from_ring * Eigen::Vector3d(0.1 * std::cos(a), 0.1 * std::sin(a), 0));
    EXPECT_LT(detect::geometricDistance(truth.ellipse, px), 0.5);
  }
}

TEST(RingTruth, VisibilityFlags) {
  const render::CameraModel cam = davis();
  const DockingPortGeometry port;
  const RingTruth front = computeRingTruth(cam, ringPoseInCamera({0, 0, 0.6}, 0.2, 0.1), port);
  EXPECT_TRUE(front.in_front && front.facing && front.visible);
  EXPECT_DOUBLE_EQ(front.fraction_in_image, 1.0);
  const RingTruth away = computeRingTruth(cam, ringPoseInCamera({0, 0, 0.6}, M_PI, 0.0), port);
  EXPECT_FALSE(away.facing);
  EXPECT_FALSE(away.visible);
  const RingTruth behind = computeRingTruth(cam, ringPoseInCamera({0, 0, -0.6}, 0.0, 0.0), port);
  EXPECT_FALSE(behind.in_front);
  EXPECT_FALSE(behind.ellipse_valid);
  // Centred on the right image edge: half the ring is outside.
  const double x_edge = (345.5 - cam.principalPoint().x()) / cam.fx() * 0.6;
  const RingTruth half = computeRingTruth(cam, ringPoseInCamera({x_edge, 0, 0.6}, 0.0, 0.0), port);
  EXPECT_NEAR(half.fraction_in_image, 0.5, 0.01);
}

TEST(RingLabel, ThreePixelBandAlongTheExactEllipse) {
  const render::CameraModel cam = davis();
  const Eigen::Isometry3d cam_from_ring = ringPoseInCamera({0.02, -0.01, 0.6}, 0.4, 0.3);
  const DockingPortGeometry port;
  const RingTruth truth = computeRingTruth(cam, cam_from_ring, port);
  const cv::Mat label = drawRingLabel(cam, cam_from_ring, port, 3);
  int on = 0;
  double worst = 0.0;
  for (int v = 0; v < label.rows; ++v)
    for (int u = 0; u < label.cols; ++u) {
      const uchar x = label.at<uchar>(v, u);
      ASSERT_TRUE(x == 0 || x == 255);  // no anti-aliasing
      if (!x) continue;
      ++on;
      worst = std::max(worst, detect::geometricDistance(truth.ellipse, Eigen::Vector2d(u, v)));
    }
  EXPECT_LE(worst, 2.3);  // 1.5 px half-width plus pixel-centre rounding
  const double a = truth.ellipse.semi_major_px, b = truth.ellipse.semi_minor_px;
  const double perimeter = M_PI * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));  // Ramanujan
  EXPECT_NEAR(on / perimeter, 3.0, 0.45);
  // Every point of the curve is covered.
  for (const auto& p : truth.ellipse.sample(360))
    EXPECT_EQ(label.at<uchar>(static_cast<int>(std::lround(p.y())), static_cast<int>(std::lround(p.x()))), 255);
}

TEST(RingLabel, MarkersAreFilledQuadrilateralsOutsideTheRing) {
  const render::CameraModel cam = davis();
  const Eigen::Isometry3d cam_from_ring = ringPoseInCamera({0, 0, 0.6}, 0.0, 0.0);
  const DockingPortGeometry port;
  const cv::Mat markers = drawMarkerLabel(cam, cam_from_ring, port);
  const double f_over_z = cam.fx() / 0.6;
  const double expected_area = 3 * port.marker_length_m * port.marker_width_m * f_over_z * f_over_z;
  EXPECT_NEAR(cv::countNonZero(markers) / expected_area, 1.0, 0.15);
  // Marker 0 sits at 90° in the ring frame; facing the camera, ring y is image -v.
  const Eigen::Vector2d m0 = cam.project(cam_from_ring * Eigen::Vector3d(0, port.marker_radius_m, 0));
  EXPECT_EQ(markers.at<uchar>(static_cast<int>(std::lround(m0.y())), static_cast<int>(std::lround(m0.x()))), 255);
  EXPECT_LT(m0.y(), cam.principalPoint().y());
}

}  // namespace
}  // namespace leo::sim
