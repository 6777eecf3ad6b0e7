// The temporal filter: follows constant velocity, gates off a far detection, takes the circle pose
// that continues its normal, coasts over misses and drops a lost track.
#include "leo/detect/pose_tracker.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "leo/core/error.h"

namespace leo::detect {
namespace {

// Window k at t = 0.01 k s; the ring moves at 0.2 m/s along x, its normal 10° off the optical axis.
WindowDetection at(int k, const Eigen::Vector3d& centre, bool found = true) {
  WindowDetection d;
  d.window.t_start_ns = 10'000'000LL * k - 1'000'000, d.window.t_end_ns = 10'000'000LL * k + 1'000'000;
  d.found = found;
  d.pose.centre_cam = centre;
  d.pose.normal_cam = Eigen::AngleAxisd(10.0 * M_PI / 180, Eigen::Vector3d::UnitY()) * Eigen::Vector3d(0, 0, -1);
  d.alternative.centre_cam = centre;
  d.alternative.normal_cam = Eigen::AngleAxisd(-10.0 * M_PI / 180, Eigen::Vector3d::UnitY()) * Eigen::Vector3d(0, 0, -1);
  return d;
}

Eigen::Vector3d truth(int k) { return {0.002 * k, 0.0, 0.6}; }

TEST(PoseTracker, FollowsConstantVelocityAndIgnoresAFarDetection) {
  std::vector<WindowDetection> d;
  for (int k = 0; k < 30; ++k) d.push_back(at(k, truth(k)));
  d[20].pose.centre_cam = d[20].alternative.centre_cam = truth(20) + Eigen::Vector3d(0.2, 0.1, 0.0);  // a glint's ellipse far off
  const auto t = trackPoses(d, PoseTrackerOptions{}, 120.0);
  ASSERT_EQ(t.size(), d.size());
  EXPECT_TRUE(t[0].valid && t[0].measured);
  EXPECT_FALSE(t[20].measured);
  EXPECT_LT((t[20].centre_cam - truth(20)).norm(), 1e-3);  // predicted through it
  EXPECT_LT((t[29].centre_cam - truth(29)).norm(), 1e-4);
  EXPECT_NEAR(t[29].velocity_m_s.x(), 0.2, 1e-3);
}

TEST(PoseTracker, TakesTheCirclePoseContinuingItsNormalUnlessTheMarkersChose) {
  std::vector<WindowDetection> d;
  for (int k = 0; k < 10; ++k) d.push_back(at(k, truth(k)));
  for (int k : {4, 6}) std::swap(d[static_cast<size_t>(k)].pose, d[static_cast<size_t>(k)].alternative);  // the pipeline's pick flips
  const auto t = trackPoses(d, PoseTrackerOptions{}, 120.0);
  const Eigen::Vector3d n0 = d[0].pose.normal_cam;
  for (int k = 0; k < 10; ++k) EXPECT_GT(t[static_cast<size_t>(k)].normal_cam.dot(n0), std::cos(0.5 * M_PI / 180)) << k;
  // A marker-chosen pose is taken even when it turns away (here half-way, by the gain).
  d[7].marker_contrast = 5.0;
  std::swap(d[7].pose, d[7].alternative);
  const auto m = trackPoses(d, PoseTrackerOptions{}, 120.0);
  EXPECT_LT(m[7].normal_cam.dot(n0), std::cos(5.0 * M_PI / 180));
}

TEST(PoseTracker, CoastsOverMissesThenDropsTheTrackAndStartsAnew) {
  std::vector<WindowDetection> d;
  for (int k = 0; k < 20; ++k) d.push_back(at(k, truth(k), k < 5 || k >= 12));
  PoseTrackerOptions o;
  o.max_coast_windows = 3;
  const auto t = trackPoses(d, o, 120.0);
  for (int k = 5; k <= 7; ++k) EXPECT_TRUE(t[static_cast<size_t>(k)].valid && !t[static_cast<size_t>(k)].measured) << k;
  for (int k = 8; k <= 11; ++k) EXPECT_FALSE(t[static_cast<size_t>(k)].valid) << k;
  EXPECT_TRUE(t[12].valid && t[12].measured);
  EXPECT_EQ(t[12].velocity_m_s, Eigen::Vector3d::Zero());  // a new track
}

TEST(PoseTracker, BadGainsAndGatesNameTheField) {
  PoseTrackerOptions o;
  o.normal_gain = 0.0;
  try {
    o.check();
    ADD_FAILURE();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "normal_gain");
  }
  o = {};
  o.gate_position_m = -1;
  EXPECT_THROW(o.check(), OptionError);
}

}  // namespace
}  // namespace leo::detect
