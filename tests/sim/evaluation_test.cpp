#include "leo/sim/truth/evaluation.h"

#include <gtest/gtest.h>

#include "leo/core/error.h"
#include "leo/sim/robot/trajectory_spec.h"
#include "leo/core/time.h"
#include "temp_dir.h"

namespace leo::sim {
namespace {

TEST(Evaluation, ErrorStatsAreTheUsualOnes) {
  const ErrorStats s = errorStats({4, 1, 3, 2, 10});
  EXPECT_DOUBLE_EQ(s.mean, 4.0);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.max, 10.0);
  EXPECT_DOUBLE_EQ(s.p95, 10.0 - 0.2 * 6.0);  // linear interpolation between 4 and 10
}

TEST(Evaluation, ScoresBothCentreDefinitionsRatesAndPose) {
  const render::CameraModel cam(render::davis346WithLens("4.5mm"));
  std::vector<LabelRow> labels;
  for (int i = 0; i <= 10; ++i)
    labels.push_back({0.1 * i, computeRingTruth(cam, ringPoseInCamera({0, 0, 0.6}, 0.0, 0.5), DockingPortGeometry{})});
  labels[8].truth.visible = labels[9].truth.visible = labels[10].truth.visible = false;
  std::vector<detect::WindowDetection> dets;
  auto window = [](double a, double b) {
    return detect::EventWindow{0, 1, std::llround(a * leo::kNsPerSecond), std::llround(b * leo::kNsPerSecond)};
  };
  for (int i = 0; i < 4; ++i) {  // four visible windows, detections 2 px off in u, 1 px in v for the ellipse
    detect::WindowDetection d;
    d.window = window(0.1 * i, 0.1 * i + 0.02);
    d.found = i != 3;  // one miss
    const RingTruth& g = labels[static_cast<size_t>(i)].truth;
    d.pose.centre_px = g.centre_px + Eigen::Vector2d(2.0, 0.0);
    d.ellipse = g.ellipse;
    d.ellipse.centre_px += Eigen::Vector2d(0.0, 1.0);
    d.pose.centre_cam = g.cam_from_ring.translation() + Eigen::Vector3d(0.01, 0, 0);
    d.pose.normal_cam = g.cam_from_ring.linear().col(2);
    dets.push_back(d);
  }
  detect::WindowDetection fp;  // a detection where the ring is out of view
  fp.window = window(0.88, 0.92);
  fp.found = true;
  dets.push_back(fp);
  detect::WindowDetection tn;
  tn.window = window(0.98, 1.0);
  dets.push_back(tn);
  const Evaluation ev = evaluateDetections(dets, labels);
  EXPECT_EQ(ev.visible, 4u);
  EXPECT_DOUBLE_EQ(ev.detectionRate(), 0.75);
  EXPECT_DOUBLE_EQ(ev.falsePositiveRate(), 0.5);
  EXPECT_NEAR(ev.centre_px.mean, 2.0, 1e-9);
  EXPECT_NEAR(ev.ellipse_centre_px.max, 1.0, 1e-9);
  EXPECT_NEAR(ev.position_m.median, 0.01, 1e-9);
  EXPECT_NEAR(ev.normal_deg.max, 0.0, 1e-6);
  const auto j = ev.json();
  EXPECT_EQ(j["centre_error_px"]["count"], 3);
  EXPECT_EQ(j["true_positives"], 3);
  EXPECT_EQ(j["misses"], 1);
  EXPECT_EQ(j["false_positives_visible"], 0);
  EXPECT_EQ(j["false_positives_not_visible"], 1);
  leo::testing::TempDir dir;
  plotCentreErrors(dir.path() / "p.png", ev);
  EXPECT_GT(std::filesystem::file_size(dir.path() / "p.png"), 1000u);
}

// The ring is visible in every window; the detector reports the ring (1 px off), a clutter ellipse
// around the ring at 2.3 times its size (centre right), one off to the side, and nothing.
TEST(Evaluation, OnlyTheRingsOwnEllipseIsFoundAnythingElseIsAFalsePositive) {
  const render::CameraModel cam(render::davis346WithLens("4.5mm"));
  std::vector<LabelRow> labels;
  for (int i = 0; i < 4; ++i)
    labels.push_back({0.1 * i, computeRingTruth(cam, ringPoseInCamera({0, 0, 0.6}, 0.0, 0.5), DockingPortGeometry{})});
  const RingTruth& g = labels[0].truth;
  ASSERT_TRUE(g.visible && g.ellipse_valid);
  std::vector<detect::WindowDetection> dets(4);
  for (int i = 0; i < 4; ++i) {
    dets[static_cast<size_t>(i)].window = detect::EventWindow{0, 1, 100'000'000LL * i, 100'000'000LL * i + 10'000'000};
    dets[static_cast<size_t>(i)].found = i < 3;
    dets[static_cast<size_t>(i)].ellipse = g.ellipse;
    dets[static_cast<size_t>(i)].pose.centre_px = g.centre_px;
    dets[static_cast<size_t>(i)].pose.normal_cam = g.cam_from_ring.linear().col(2);
  }
  dets[0].ellipse.centre_px.x() += 1.0;
  dets[1].ellipse.semi_major_px *= 2.3;
  dets[1].ellipse.semi_minor_px *= 2.3;
  dets[2].ellipse.centre_px.x() += 3.0 * g.ellipse.semi_major_px;
  const Evaluation ev = evaluateDetections(dets, labels);
  EXPECT_TRUE(ev.windows[0].true_positive);
  EXPECT_GT(ev.windows[0].ellipse_iou, 0.9);
  EXPECT_NEAR(ev.windows[1].ellipse_iou, 1.0 / (2.3 * 2.3), 1e-3);
  EXPECT_TRUE(ev.windows[1].false_positive);
  EXPECT_TRUE(ev.windows[2].false_positive);
  EXPECT_EQ(ev.windows[2].ellipse_iou, 0.0);
  EXPECT_FALSE(ev.windows[3].false_positive || ev.windows[3].true_positive);
  EXPECT_EQ(ev.true_positives, 1u);
  EXPECT_EQ(ev.misses(), 3u);
  EXPECT_EQ(ev.false_positives_visible, 2u);
  EXPECT_DOUBLE_EQ(ev.detectionRate(), 0.25);
  EXPECT_EQ(ev.ellipse_centre_px.count, 1u);  // errors are over the true positive only
  EXPECT_NEAR(ev.ellipse_centre_px.max, 1.0, 1e-9);
  EXPECT_EQ(ev.json()["match"], "ellipse IoU >= 0.6");

  // A looser match takes the clutter ellipse (IoU 0.19) for the ring.
  const Evaluation loose = evaluateDetections(dets, labels, EvaluationOptions{0.15});
  EXPECT_EQ(loose.true_positives, 2u);
  EXPECT_EQ(loose.json()["match"], "ellipse IoU >= 0.15");
}

TEST(Evaluation, AMatchThresholdOutsideZeroToOneIsRefused) {
  for (double bad : {0.0, -0.5, 1.5, std::nan("")}) {
    try {
      EvaluationOptions{bad}.check();
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--min-ellipse-iou: expected a number in (0, 1], got"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace leo::sim
