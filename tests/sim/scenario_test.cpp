#include "leo/sim/benchmarks/detection_benchmark.h"
#include "leo/sim/datasets/dataset.h"
#include "leo/sim/studies/lighting_study.h"
#include "leo/sim/studies/convergence_study.h"
#include "leo/sim/truth/ring_truth.h"
#include "leo/sim/config/scenario.h"

#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <filesystem>

#include "temp_dir.h"

namespace leo::sim {
namespace {
namespace fs = std::filesystem;
using leo::testing::TempDir;

std::vector<fs::path> shippedConfigs() {
  std::vector<fs::path> files;
  for (const char* dir : {"scenes", "configs"})
    for (const auto& e : fs::recursive_directory_iterator(fs::path(LEOSIM_SOURCE_DIR) / dir))
      if (e.path().extension() == ".yaml") files.push_back(e.path());
  return files;
}

TEST(Scenario, EveryShippedConfigLoads) {
  const auto files = shippedConfigs();
  EXPECT_FALSE(files.empty());
  for (const auto& f : files) {
    if (f.parent_path().filename() == "augmentation") {
      // Augmentation presets only choose a panel: they load on top of a scenario.
      const fs::path combined = fs::temp_directory_path() / ("leosim-combined-" + std::to_string(::getpid()) + ".yaml");
      std::ofstream(combined) << "extends: [" << (fs::path(LEOSIM_SOURCE_DIR) / "configs/scenarios/default.yaml").string() << ", "
                              << f.string() << "]\n";
      EXPECT_NO_THROW(loadScenario(combined)) << f;
      fs::remove(combined);
    } else if (f.filename() == "suite.yaml") {
      EXPECT_NO_THROW(loadDetectionBenchmarkSuite(f)) << f;
    } else if (f.parent_path().filename() == "datasets") {
      EXPECT_NO_THROW(loadDatasetConfig(f)) << f;
    } else if (f.parent_path().filename() == "studies" && f.filename().string().rfind("convergence_", 0) == 0) {
      // Quality lists for `leosim study convergence`, read over a scenario.
      ConvergenceStudyOptions o;
      EXPECT_NO_THROW(readQualitiesFile(f, loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "configs/scenarios/default.yaml"), o)) << f;
      EXPECT_FALSE(o.qualities.empty()) << f;
    } else if (f.parent_path().filename() == "studies") {
      EXPECT_NO_THROW(loadLightingStudy(f)) << f;
    } else {
      EXPECT_NO_THROW(loadScenario(f)) << f;
    }
  }
}

TEST(Scenario, DefaultScenarioKeepsTheRingInViewAndFollowsThePath) {
  const Scenario s = loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "configs/scenarios/default.yaml");
  ASSERT_TRUE(s.trajectory);
  const render::CameraModel cam(s.bench.camera);
  // The generator's poses are reproduced by IK + FK: start at 1.0 m, end at 0.45 m.
  EXPECT_NEAR(s.camFromRingAt(s.startTime()).translation().z(), 1.0, 1e-9);
  EXPECT_NEAR(s.camFromRingAt(s.endTime()).translation().z(), 0.45, 1e-9);
  for (double t = s.startTime(); t <= s.endTime(); t += 0.1) {
    const RingTruth truth = computeRingTruth(cam, s.camFromRingAt(t), s.bench.port);
    EXPECT_TRUE(truth.visible) << "t = " << t;
  }
}

TEST(Scenario, SlowDriftMovesAtOnePointFiveMillimetresPerSecond) {
  const Scenario s = loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "configs/scenarios/slow_drift.yaml");
  for (double t = 3.0; t <= 7.0; t += 0.5) {
    const Scenario::Twist v = s.ringVelocityInCamera(t);
    EXPECT_NEAR(v.linear_m_s.norm(), 1.5e-3, 0.05 * 1.5e-3) << "t = " << t;
    EXPECT_LT(v.angular_rad_s.norm(), 1e-3);
  }
  const Scenario::Twist rest = s.ringVelocityInCamera(s.endTime() + 1.0);
  EXPECT_EQ(rest.linear_m_s.norm(), 0.0);
}

TEST(Scenario, WaypointTrajectoryInCameraAndJointForms) {
  TempDir dir;
  const auto bench = fs::path(LEOSIM_SOURCE_DIR) / "scenes/leo_bench.yaml";
  const auto f = dir.write("s.yaml", "extends: " + bench.string() +
                                         "\ntrajectory:\n  waypoints:\n"
                                         "    - ring_in_camera: {translation_m: [0.0, 0.0, 0.7]}\n      time_s: 0\n"
                                         "    - ring_in_camera: {translation_m: [0.05, 0.0, 0.6], rotation: {rpy_deg: [170, 10, 0]}}\n"
                                         "      time_s: 3\n      pause_s: 1\n");
  const Scenario s = loadScenario(f);
  EXPECT_EQ(s.trajectory_kind, "waypoints");
  EXPECT_DOUBLE_EQ(s.endTime(), 4.0);
  EXPECT_LT((s.camFromRingAt(0.0).translation() - Eigen::Vector3d(0, 0, 0.7)).norm(), 1e-9);
  EXPECT_LT((s.camFromRingAt(3.5).translation() - Eigen::Vector3d(0.05, 0, 0.6)).norm(), 1e-9);
}

TEST(Scenario, TrajectoryErrorsPointAtTheWaypoint) {
  TempDir dir;
  const auto bench = fs::path(LEOSIM_SOURCE_DIR) / "scenes/leo_bench.yaml";
  const auto f = dir.write("s.yaml", "extends: " + bench.string() +
                                         "\ntrajectory:\n  waypoints:\n"
                                         "    - joints_deg: [0, -90, 90, 0, 90, 0]\n      time_s: 0\n"
                                         "    - joints_deg: [0, -90, 90, 0, 90, 300]\n      time_s: 2.5\n");
  try {
    loadScenario(f);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), f.lexically_normal().string() +
                                         ":6:7: key 'trajectory.waypoints[1]': expected joint 6 (wrist_3) speed within 180 deg/s "
                                         "on the way here, got 225 deg/s at t = 1.25 s");
  }
  const auto g = dir.write(
      "t.yaml", "extends: " + bench.string() + "\ntrajectory:\n  waypoints:\n    - ring_in_camera: {translation_m: [0.0, 0.0, 3.0]}\n");
  try {
    loadScenario(g);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), g.lexically_normal().string() +
                                         ":4:7: key 'trajectory.waypoints[0]': expected a pose within the UR5e's reach and joint limits, "
                                         "got ring at [0, 0, 3] m in the camera frame");
  }
  const auto h =
      dir.write("u.yaml", "extends: " + bench.string() + "\ntrajectory:\n  generator: approach\n  approach: {from_range_m: 2.5}\n");
  try {
    loadScenario(h);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              h.lexically_normal().string() +
                  ":4:13: key 'trajectory.approach (pose 1 of 12)': expected a pose within the UR5e's reach and joint "
                  "limits, got ring at [0, 0, 2.5] m in the camera frame");
  }
}

}  // namespace
}  // namespace leo::sim

namespace leo::sim {
namespace {

TEST(Scenario, DetectionWindowPresetsSetCountOrTimeWindows) {
  leo::testing::TempDir dir;
  const std::string src = LEOSIM_SOURCE_DIR;
  const auto big = dir.write(
      "big.yaml", "extends: [" + src + "/configs/scenarios/default.yaml, " + src + "/configs/presets/detection/window_35k.yaml]\n");
  EXPECT_EQ(loadScenario(big).detection.window.events_per_window, 35000);
  const auto timed = dir.write(
      "timed.yaml", "extends: [" + src + "/configs/scenarios/default.yaml, " + src + "/configs/presets/detection/window_10ms.yaml]\n");
  const Scenario t = loadScenario(timed);
  EXPECT_EQ(t.detection.window.mode, detect::EventWindowOptions::Mode::kTime);
  EXPECT_DOUBLE_EQ(t.detection.window.window_s, 0.01);
  EXPECT_EQ(t.detection.window.min_events, 5000);
  const auto bad = dir.write("bad.yaml", "detect: {window: frames}\n");
  try {
    loadScenario(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), bad.string() + ":1:18: key 'detect.window': expected one of events, time, got frames");
  }
}

// What the converged-events quality resolves to (configs/presets/quality/converged_events.yaml).
void expectConvergedEventsQuality(const Scenario& s) {
  EXPECT_EQ(s.run.sampler, render::SamplerKind::kSobol);
  EXPECT_EQ(s.run.light_sampling, render::LightSampling::kEstimated);
  EXPECT_EQ(s.run.diffuse_filter_radius_px, 8);
  EXPECT_DOUBLE_EQ(s.run.diffuse_filter_path_share, 0.25);
  EXPECT_TRUE(s.run.adaptive_sampling.enabled);
  EXPECT_EQ(s.run.adaptive_sampling.min_samples_per_pixel, 4);
  EXPECT_EQ(s.run.adaptive_sampling.max_samples_per_pixel, 32);
  EXPECT_DOUBLE_EQ(s.run.adaptive_sampling.target_log_error, 0.05);
  EXPECT_FALSE(s.run.sampling.adaptive);
  EXPECT_DOUBLE_EQ(s.run.sampling.rate_hz, 40.0);
  EXPECT_EQ(s.aps.sub_frames_per_exposure, 0);
}

TEST(Scenario, ConvergedEventsPresetSetsTheRenderQualityAndKeepsTheRest) {
  leo::testing::TempDir dir;
  const std::string src = LEOSIM_SOURCE_DIR;
  const auto file = dir.write("converged.yaml", "extends: [" + src + "/configs/scenarios/default.yaml, " + src +
                                                    "/configs/presets/quality/converged_events.yaml]\n");
  const Scenario s = loadScenario(file);
  expectConvergedEventsQuality(s);
  // The APS exposures held at their starts fall on every other frame.
  EXPECT_DOUBLE_EQ(std::fmod(s.run.sampling.rate_hz, s.aps.frame_rate_hz), 0.0);
  // The default scenario's window and the rest of its sensor stay.
  EXPECT_DOUBLE_EQ(s.run.end_s, 1.5);
  EXPECT_EQ(s.run.max_depth, 4);
  EXPECT_DOUBLE_EQ(s.aps.exposure_s, 0.0005);
}

TEST(Scenario, EveryShippedScenarioAndAFileWithoutAPresetRenderAtTheConvergedEventsQuality) {
  namespace fs = std::filesystem;
  const fs::path src = LEOSIM_SOURCE_DIR;
  int scenarios = 0;
  for (const fs::path& folder : {src / "configs/scenarios", src / "configs/benchmarks/detection"}) {
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
      if (entry.path().extension() != ".yaml" || entry.path().filename() == "suite.yaml" || entry.path().filename() == "quality.yaml")
        continue;
      SCOPED_TRACE(entry.path().string());
      expectConvergedEventsQuality(loadScenario(entry.path()));
      ++scenarios;
    }
  }
  EXPECT_GE(scenarios, 62);  // 10, the matrix's 30 and the benchmark's 22
  // A user's file that names the bench and nothing of the render gets the same quality.
  leo::testing::TempDir dir;
  expectConvergedEventsQuality(loadScenario(dir.write("mine.yaml", "extends: " + (src / "scenes/leo_bench.yaml").string() + "\n")));
  expectConvergedEventsQuality(loadScenario(dir.write("bare.yaml", "name: bare\n")));
}

TEST(Scenario, TheLegacyPresetStillGivesTheQualityShippedBefore) {
  leo::testing::TempDir dir;
  const std::string src = LEOSIM_SOURCE_DIR;
  const Scenario s = loadScenario(dir.write(
      "legacy.yaml", "extends: [" + src + "/configs/scenarios/default.yaml, " + src + "/configs/presets/quality/legacy_4spp.yaml]\n"));
  EXPECT_EQ(s.run.sampler, render::SamplerKind::kIndependent);
  EXPECT_EQ(s.run.light_sampling, render::LightSampling::kPower);
  EXPECT_EQ(s.run.samples_per_pixel, 4);
  EXPECT_FALSE(s.run.adaptive_sampling.enabled);
  EXPECT_EQ(s.run.diffuse_filter_radius_px, 0);
  EXPECT_TRUE(s.run.sampling.adaptive);
  EXPECT_DOUBLE_EQ(s.run.sampling.min_rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(s.run.sampling.max_rate_hz, 400.0);
  EXPECT_EQ(s.aps.sub_frames_per_exposure, 1);
}

TEST(Scenario, EllipseRefinementIsConfigurableAndBadValuesAreNamed) {
  leo::testing::TempDir dir;
  const auto off = dir.write("off.yaml", "detect: {refine: {enabled: false, perimeter_samples: 48}}\n");
  const Scenario s = loadScenario(off);
  EXPECT_FALSE(s.detection.refine.enabled);
  EXPECT_EQ(s.detection.refine.perimeter_samples, 48);
  EXPECT_TRUE(loadScenario(dir.write("default.yaml", "name: x\n")).detection.refine.enabled);
  const auto bad = dir.write("bad.yaml", "detect:\n  refine:\n    perimeter_samples: 3\n");
  try {
    loadScenario(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), bad.string() + ":3:24: key 'detect.refine.perimeter_samples': expected an integer >= 8, got 3");
  }
}

}  // namespace
}  // namespace leo::sim
