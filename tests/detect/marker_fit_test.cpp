// The markers pick the true circle pose and give the roll, on event counts drawn from a known pose.
#include "leo/detect/marker_fit.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "leo/core/rng.h"
#include "leo/detect/conic.h"
#include "leo/detect/ellipse_fit.h"

namespace leo::detect {
namespace {

constexpr double kRingRadius = 0.10;

Eigen::Isometry3d ringPose(double yaw_deg, double tilt_deg, double roll_deg, const Eigen::Vector3d& t) {
  // Facing the camera (ring z towards it), then turned.
  const Eigen::Matrix3d facing = (Eigen::Matrix3d() << 1, 0, 0, 0, -1, 0, 0, 0, -1).finished();
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix() *
               Eigen::AngleAxisd(tilt_deg * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix() * facing *
               Eigen::AngleAxisd(roll_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  x.translation() = t;
  return x;
}

struct Scene {
  render::CameraModel camera{render::davis346WithLens("4.5mm")};
  std::vector<float> counts;
  std::array<CirclePose, 2> poses;
};

// Ring events along the circle, events on each marker (over its whole area, or only along its edges,
// as the bench's uniform tape gives them), and scattered noise.
Scene makeScene(const Eigen::Isometry3d& cam_from_ring, const MarkerLayout& layout, double marker_events, bool outline_only = false) {
  Scene s;
  const int w = s.camera.width(), h = s.camera.height();
  s.counts.assign(static_cast<size_t>(w) * static_cast<size_t>(h), 0.0f);
  auto add = [&](const Eigen::Vector3d& p_ring, float n) {
    const auto px = s.camera.projectInFront(cam_from_ring * p_ring);
    if (!px) return;
    const int x = static_cast<int>(std::lround(px->x())), y = static_cast<int>(std::lround(px->y()));
    if (x >= 0 && y >= 0 && x < w && y < h) s.counts[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)] += n;
  };
  std::vector<Eigen::Vector2d> ring_px;
  for (int i = 0; i < 720; ++i) {
    const double a = 2 * M_PI * i / 720;
    const Eigen::Vector3d p(kRingRadius * std::cos(a), kRingRadius * std::sin(a), 0.0);
    add(p, 1.0f);
    ring_px.push_back(s.camera.project(cam_from_ring * p));
  }
  for (double a_deg : layout.angles_deg)
    for (double du = -0.5; du <= 0.5; du += 0.1)
      for (double dv = -0.5; dv <= 0.5; dv += 0.1) {
        if (outline_only && std::abs(du) < 0.45 && std::abs(dv) < 0.45) continue;
        const double a = a_deg * M_PI / 180;
        const Eigen::Vector3d c(layout.radius_m * std::cos(a), layout.radius_m * std::sin(a), 0.0);
        const Eigen::Vector3d tangent(-std::sin(a), std::cos(a), 0.0), radial(std::cos(a), std::sin(a), 0.0);
        add(c + du * layout.length_m * tangent + dv * layout.width_m * radial, static_cast<float>(marker_events / 121.0));
      }
  RandomSequence rng(3, RngStream::kTest);
  for (auto& v : s.counts) v += rng.uniform() < 0.05 ? 1.0f : 0.0f;
  const auto conic = fitEllipseConic(ring_px);
  EXPECT_TRUE(conic.has_value());
  s.poses = circlePosesFromConic(*conic, s.camera.K(), kRingRadius);
  return s;
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

TEST(MarkerFit, ThreeEqualMarkersRepeatEvery120DegreesOtherLayoutsEvery360) {
  EXPECT_DOUBLE_EQ(MarkerLayout{}.symmetryDeg(), 120.0);
  MarkerLayout odd;
  odd.angles_deg = {0.0, 100.0, 250.0};
  EXPECT_DOUBLE_EQ(odd.symmetryDeg(), 360.0);
}

TEST(MarkerFit, PicksTheTrueCirclePoseAndTheRollWhicheverWayTheRingIsTurned) {
  const MarkerLayout layout;
  for (const auto& [yaw, tilt, roll] : std::vector<std::array<double, 3>>{{25, 10, 0}, {-30, 15, 40}, {10, -35, 75}, {35, 25, 100}}) {
    const Eigen::Isometry3d truth = ringPose(yaw, tilt, roll, {0.02, -0.01, 0.6});
    const Scene s = makeScene(truth, layout, 300.0);
    const Eigen::Vector3d n_true = truth.linear().col(2);
    // The two circle poses differ here by far more than the tolerance below.
    ASSERT_GT(angleDeg(s.poses[0].normal_cam, s.poses[1].normal_cam), 10.0);
    const auto fit = fitMarkers(s.counts, s.camera.width(), s.camera.height(), s.camera, s.poses, layout);
    ASSERT_TRUE(fit) << yaw << " " << tilt;
    EXPECT_LT(angleDeg(s.poses[static_cast<size_t>(fit->pose)].normal_cam, n_true), 1.0) << yaw << " " << tilt;
    EXPECT_GT(fit->contrast, 2.0);
    // Roll modulo 120°: the angle between the found and true x axes, folded.
    const Eigen::Vector3d x_true = truth.linear().col(0);
    const double a = std::atan2(x_true.cross(fit->x_axis_cam).dot(n_true), x_true.dot(fit->x_axis_cam)) * 180 / M_PI;
    EXPECT_LT(std::abs(std::remainder(a, 120.0)), 2.0) << yaw << " " << tilt << " " << roll;
  }
}

// Only perspective tells the two poses' markers apart (they are near mirror images), by a few
// pixels at 0.6 m: the fit must find them from the events along the markers' edges alone.
TEST(MarkerFit, PicksTheTrueCirclePoseFromTheMarkersOutlines) {
  const MarkerLayout layout;
  for (const auto& [yaw, tilt, roll] : std::vector<std::array<double, 3>>{{20, 10, 10}, {-25, -15, 55}, {12, 28, 95}, {-30, 20, 30}}) {
    const Eigen::Isometry3d truth = ringPose(yaw, tilt, roll, {-0.03, 0.02, 0.6});
    const Scene s = makeScene(truth, layout, 300.0, true);
    const Eigen::Vector3d n_true = truth.linear().col(2);
    ASSERT_GT(angleDeg(s.poses[0].normal_cam, s.poses[1].normal_cam), 10.0);
    const auto fit = fitMarkers(s.counts, s.camera.width(), s.camera.height(), s.camera, s.poses, layout);
    ASSERT_TRUE(fit) << yaw << " " << tilt;
    EXPECT_LT(angleDeg(s.poses[static_cast<size_t>(fit->pose)].normal_cam, n_true), 1.0) << yaw << " " << tilt;
    const Eigen::Vector3d x_true = truth.linear().col(0);
    const double a = std::atan2(x_true.cross(fit->x_axis_cam).dot(n_true), x_true.dot(fit->x_axis_cam)) * 180 / M_PI;
    EXPECT_LT(std::abs(std::remainder(a, 120.0)), 2.0) << yaw << " " << tilt << " " << roll;
  }
}

TEST(MarkerFit, WithoutMarkersTheContrastSaysSo) {
  const Scene s = makeScene(ringPose(20, 10, 0, {0, 0, 0.6}), MarkerLayout{}, 0.0);
  const auto fit = fitMarkers(s.counts, s.camera.width(), s.camera.height(), s.camera, s.poses, MarkerLayout{});
  ASSERT_TRUE(fit);
  EXPECT_LT(fit->contrast, 2.0);  // the pipeline trusts the markers from 2 up (min_marker_contrast)
}

}  // namespace
}  // namespace leo::detect
