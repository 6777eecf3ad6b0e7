#include "leo/sim/studies/lighting_study.h"

#include <gtest/gtest.h>

#include "leo/core/error.h"
#include "temp_dir.h"

namespace leo::sim {
namespace {
using leo::testing::TempDir;

std::string studyText(const std::string& grid) {
  return "study:\n  scenario: " + std::string(LEOSIM_SOURCE_DIR) + "/configs/scenarios/default.yaml\n" +
         "  run: {start_s: 0.0, end_s: 0.01, samples_per_pixel: 1, max_depth: 1, adaptive_sampling: {enabled: false}}\n" + grid;
}

TEST(LightingStudy, GridAppliesEachSettingAndTabulatesEveryRun) {
  TempDir dir;
  const auto file = dir.write(
      "s.yaml", studyText("  sun_azimuth_deg: [90, 180]\n  sun_elevation_deg: [30]\n  earthshine_scale: [0.5]\n  colocated: [false]\n"));
  const LightingStudy study = loadLightingStudy(file);
  ASSERT_EQ(study.settings.size(), 2u);
  EXPECT_EQ(study.settings[1].name, "sun_az180_el30_earthshine0.5_colocatedoff");
  const Scenario s = applyLightingSetting(*study.scenario, study.settings[1]);
  ASSERT_TRUE(s.lighting.sun);
  EXPECT_TRUE(s.lighting.sun->direction_to_sun_world.isApprox(Eigen::Vector3d(-std::cos(M_PI / 6), 0.0, 0.5), 1e-12));
  EXPECT_FALSE(s.lighting.colocated);
  ASSERT_EQ(s.lighting.earthshine.size(), study.scenario->lighting.earthshine.size());
  // The stated brightness is scaled, and so the luminance it resolves to.
  EXPECT_EQ(s.lighting.earthshine[0].panel.emission.value, study.scenario->lighting.earthshine[0].panel.emission.value);
  EXPECT_EQ(s.lighting.earthshine[0].panel.emission.scale, 0.5);
  EXPECT_DOUBLE_EQ(s.lighting.earthshine[0].panel.luminanceCdM2(), 0.5 * study.scenario->lighting.earthshine[0].panel.luminanceCdM2());
  EXPECT_NE(s.variant, "");

  const LightingStudyResult result = runLightingStudy(study, dir.path() / "out", 2);
  EXPECT_TRUE(result.missing.empty());
  EXPECT_EQ(result.settings_run, 2);
  const auto& rows = result.rows;
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& r : rows) {
    ASSERT_TRUE(r.roi_saturation_mean_percent);
    EXPECT_GE(*r.roi_saturation_mean_percent, 0.0);
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "out/settings" / r.setting.name / "summary.json"));
  }
  const std::string csv = leo::testing::readFile(dir.path() / "out/study.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out/plots/lighting_study.png"));
}

// Each shard runs only its settings; the table waits for the last one and then equals a
// single process's, byte for byte.
TEST(LightingStudy, TwoShardsIntoOneFolderEqualOneStudy) {
  TempDir dir;
  const auto file = dir.write("s.yaml", studyText("  sun_azimuth_deg: [90, 180, 270]\n  sun_elevation_deg: [30]\n"));
  const LightingStudy study = loadLightingStudy(file);
  const auto whole = dir.path() / "whole", sharded = dir.path() / "sharded";
  ASSERT_TRUE(runLightingStudy(study, whole, 2).missing.empty());

  const LightingStudyResult second = runLightingStudy(study, sharded, 2, {1, 2});
  EXPECT_EQ(second.settings_run, 1);
  EXPECT_EQ(second.missing, (std::vector<std::string>{study.settings[0].name, study.settings[2].name}));
  EXPECT_TRUE(second.rows.empty());
  EXPECT_FALSE(std::filesystem::exists(sharded / "study.csv"));
  const LightingStudyResult first = runLightingStudy(study, sharded, 2, {0, 2});
  EXPECT_EQ(first.settings_run, 2);
  EXPECT_TRUE(first.missing.empty());
  EXPECT_EQ(leo::testing::readFile(sharded / "study.csv"), leo::testing::readFile(whole / "study.csv"));
  for (const auto& setting : study.settings)
    for (const char* f : {"events.h5", "labels.csv", "saturation.csv"})
      EXPECT_TRUE(leo::testing::readFile(sharded / "settings" / setting.name / f) ==
                  leo::testing::readFile(whole / "settings" / setting.name / f))
          << setting.name << "/" << f;
  // A finished shard run again does nothing.
  EXPECT_EQ(runLightingStudy(study, sharded, 2, {1, 2}).settings_run, 1);
}

TEST(LightingStudy, BadGridsNameTheKey) {
  TempDir dir;
  const auto lone = dir.write("lone.yaml", studyText("  sun_azimuth_deg: [90]\n"));
  try {
    loadLightingStudy(lone);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'study.sun_elevation_deg': expected a list of angles (azimuth and elevation come together)"),
              std::string::npos)
        << e.what();
  }
  const auto co = dir.write("co.yaml", studyText("  colocated: [maybe]\n"));
  EXPECT_THROW(loadLightingStudy(co), InputError);
}

}  // namespace
}  // namespace leo::sim
