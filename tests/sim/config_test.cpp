// Every kind of config mistake, with the exact one-line message the user sees.
#include <gtest/gtest.h>

#include "leo/sim/config/config_reader.h"
#include "leo/sim/config/scenario.h"
#include "temp_dir.h"

namespace leo::sim {
namespace {
using leo::testing::TempDir;

std::string loadError(const std::filesystem::path& file) {
  try {
    loadScenario(file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

class ConfigErrors : public ::testing::Test {
 protected:
  TempDir dir;
  std::string path(const std::string& name) const { return (dir.path() / name).lexically_normal().string(); }
};

TEST_F(ConfigErrors, UnknownKeyIsRejectedWithTheKnownOnes) {
  const auto f = dir.write("s.yaml", "camera:\n  f_numbr: 2.0\n");
  EXPECT_EQ(loadError(f), path("s.yaml") +
                              ":2:3: key 'camera.f_numbr': unknown key (expected one of: distortion f_number focal_length_mm "
                              "height_px lens pixel_pitch_um principal_point_px width_px world_from_cam)");
}

TEST_F(ConfigErrors, UnknownTopLevelKey) {
  const auto f = dir.write("s.yaml", "seed: 3\nsun: {illuminance_lux: 5}\n");
  EXPECT_EQ(loadError(f).rfind(path("s.yaml") + ":2:1: key 'sun': unknown key (expected one of: camera ", 0), 0u) << loadError(f);
}

TEST_F(ConfigErrors, WrongType) {
  const auto f = dir.write("s.yaml", "camera:\n  focal_length_mm: wide\n");
  EXPECT_EQ(loadError(f), path("s.yaml") + ":2:20: key 'camera.focal_length_mm': expected a number, got wide");
  const auto g = dir.write("t.yaml", "camera:\n  world_from_cam: {translation_m: [1, 2]}\n");
  EXPECT_EQ(loadError(g),
            path("t.yaml") + ":2:35: key 'camera.world_from_cam.translation_m': expected a list of 3 numbers, got a list of 2 items");
  const auto h = dir.write("u.yaml", "camera: 5\n");
  EXPECT_EQ(loadError(h), path("u.yaml") + ":1:9: key 'camera': expected a map, got 5");
}

TEST_F(ConfigErrors, OutOfRangeValuePointsAtTheValue) {
  const auto f = dir.write("s.yaml", "camera:\n  f_number: -5\n");
  EXPECT_EQ(loadError(f), path("s.yaml") + ":2:13: key 'camera.f_number': expected a number in [0.5, 64], got -5");
  const auto g = dir.write("t.yaml", "mockup:\n  port:\n    ring_width_m: 0.5\n");
  EXPECT_EQ(loadError(g), path("t.yaml") + ":3:19: key 'mockup.port.ring_width_m': expected a number in (0, ring_radius_m = 0.1), got 0.5");
  const auto h = dir.write("u.yaml", "camera: {lens: 8mm}\n");
  EXPECT_EQ(loadError(h), path("u.yaml") + ":1:16: key 'camera.lens': expected one of 4.5mm, 6mm, 12mm, got 8mm");
}

TEST_F(ConfigErrors, MissingFile) {
  EXPECT_EQ(loadError(dir.path() / "nope.yaml"), path("nope.yaml") + ": cannot open config file (no such file)");
}

TEST_F(ConfigErrors, MalformedYaml) {
  const auto f = dir.write("s.yaml", "camera:\n  lens: [4.5mm\n");
  EXPECT_EQ(loadError(f).rfind(path("s.yaml") + ":3:1: malformed YAML: ", 0), 0u) << loadError(f);
  const auto g = dir.write("t.yaml", "seed: 1\nseed: 2\n");
  EXPECT_EQ(loadError(g), path("t.yaml") + ":2:1: key 'seed' appears twice");
  const auto h = dir.write("u.yaml", "- 1\n- 2\n");
  EXPECT_EQ(loadError(h), path("u.yaml") + ":1:1: expected a map of settings at the top of the file, got a list of 2 items");
}

TEST_F(ConfigErrors, BadIncludePointsAtTheExtendsLine) {
  const auto f = dir.write("s.yaml", "seed: 1\nextends: base/missing.yaml\n");
  EXPECT_EQ(loadError(f), path("s.yaml") + ":2:10: key 'extends': cannot open '" + path("base/missing.yaml") + "' (no such file)");
  const auto g = dir.write("t.yaml", "extends: {a: 1}\n");
  EXPECT_EQ(loadError(g), path("t.yaml") + ":1:10: key 'extends': expected a file name or a list of file names, got a map");
}

TEST_F(ConfigErrors, IncludeCycleIsNamed) {
  dir.write("a.yaml", "extends: b.yaml\n");
  dir.write("b.yaml", "extends: a.yaml\n");
  EXPECT_EQ(loadError(dir.path() / "a.yaml"), path("b.yaml") + ":1:10: key 'extends': include cycle a.yaml -> b.yaml -> a.yaml");
}

TEST_F(ConfigErrors, ErrorInAnExtendedFilePointsAtThatFile) {
  dir.write("presets/lens.yaml", "camera:\n  lens: 6mm\n  f_number: 0.1\n");
  const auto f = dir.write("s.yaml", "extends: presets/lens.yaml\nseed: 4\n");
  EXPECT_EQ(loadError(f), path("presets/lens.yaml") + ":3:13: key 'camera.f_number': expected a number in [0.5, 64], got 0.1");
}

TEST(ConfigMerge, LaterFilesOverrideEarlierOnesKeyByKey) {
  TempDir dir;
  dir.write("base.yaml", "camera: {lens: 6mm, f_number: 2.0}\nseed: 1\n");
  dir.write("preset.yaml", "camera: {f_number: 4.0}\n");
  const auto f = dir.write("s.yaml", "extends: [base.yaml, preset.yaml]\nseed: 9\n");
  const Scenario s = loadScenario(f);
  EXPECT_EQ(s.seed, 9u);
  EXPECT_DOUBLE_EQ(s.bench.camera.focal_length_mm, 6.0);  // from base
  EXPECT_DOUBLE_EQ(s.bench.camera.f_number, 4.0);         // preset over base
}

TEST(ConfigMerge, FileNamesResolveAgainstTheFileTheyAreWrittenIn) {
  TempDir dir;
  dir.write("bench/models/m.pt", "x");
  dir.write("bench/base.yaml", "detect: {model: models/m.pt}\n");
  const auto f = dir.write("scenarios/deep/s.yaml", "extends: ../../bench/base.yaml\n");
  const Scenario s = loadScenario(f);
  ASSERT_TRUE(s.model);
  EXPECT_TRUE(std::filesystem::equivalent(*s.model, dir.path() / "bench/models/m.pt"));
  const auto g = dir.write("scenarios/t.yaml", "detect: {model: models/m.pt}\n");
  const auto norm = [&](const char* p) { return (dir.path() / p).lexically_normal().string(); };
  EXPECT_EQ(loadError(g), norm("scenarios/t.yaml") + ":1:17: key 'detect.model': expected an existing ring-filter model file (" +
                              norm("scenarios/models/m.pt") + " is missing), got models/m.pt");
}

TEST(ConfigReader, ReadsTypedValuesAndTransforms) {
  const auto root = parseConfigText(
      "n: 2.5\ni: 7\nb: true\ns: hi\nv: [1, 2, 3]\n"
      "pose: {translation_m: [1, 0, 0], rotation: {axis_angle_deg: [0, 0, 1, 90]}}\n",
      "mem.yaml");
  ConfigReader r(*root, "");
  EXPECT_DOUBLE_EQ(r.number("n", 0), 2.5);
  EXPECT_EQ(r.integer("i", 0), 7);
  EXPECT_TRUE(r.boolean("b", false));
  EXPECT_EQ(r.string("s", ""), "hi");
  EXPECT_EQ(r.vector<3>("v", Eigen::Vector3d::Zero()), Eigen::Vector3d(1, 2, 3));
  EXPECT_DOUBLE_EQ(r.number("absent", 4.0), 4.0);
  ConfigReader pose = r.section("pose");
  const Eigen::Isometry3d t = readTransform(pose, Eigen::Isometry3d::Identity());
  EXPECT_LT((t * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(1, 1, 0)).norm(), 1e-12);
  EXPECT_NO_THROW(rejectUnusedKeys(*root));
}

TEST(ConfigReader, IntegerAndBooleanErrors) {
  const auto root = parseConfigText("i: 2.5\nb: yes\n", "mem.yaml");
  ConfigReader r(*root, "top");
  try {
    r.integer("i", 0);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "mem.yaml:1:4: key 'top.i': expected an integer, got 2.5");
  }
  try {
    r.boolean("b", false);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "mem.yaml:2:4: key 'top.b': expected true or false, got yes");
  }
}

}  // namespace
}  // namespace leo::sim

namespace leo::sim {
namespace {

TEST_F(ConfigErrors, RenderQualityKeysAreReadAndCheckedWhereTheyAreWritten) {
  const auto good = dir.write(
      "q.yaml", "run:\n  sampler: sobol\n  light_sampling: all_at_first_vertex\n  adaptive_sampling: {max_samples_per_pixel: 16}\n");
  const Scenario s = loadScenario(good);
  EXPECT_EQ(s.run.sampler, render::SamplerKind::kSobol);
  EXPECT_EQ(s.run.light_sampling, render::LightSampling::kAllAtFirstVertex);
  EXPECT_TRUE(s.run.adaptive_sampling.enabled);
  EXPECT_EQ(s.run.adaptive_sampling.max_samples_per_pixel, 16);
  EXPECT_EQ(s.run.adaptive_sampling.log_floor_cd_m2, 0.0);  // resolved from the DVS when rendering

  const auto sampler = dir.write("a.yaml", "run:\n  sampler: halton\n");
  EXPECT_EQ(loadError(sampler), path("a.yaml") + ":2:12: key 'run.sampler': expected one of independent, sobol, got halton");
  const auto cap = dir.write("b.yaml", "run:\n  adaptive_sampling: {min_samples_per_pixel: 8, max_samples_per_pixel: 4}\n");
  EXPECT_EQ(loadError(cap).rfind(path("b.yaml") + ":2:", 0), 0u) << loadError(cap);
  EXPECT_NE(loadError(cap).find("adaptive_sampling.max_samples_per_pixel"), std::string::npos) << loadError(cap);
  const auto floor = dir.write("c.yaml", "run:\n  adaptive_sampling: {log_floor_cd_m2: -1}\n");
  EXPECT_NE(loadError(floor).find("log_floor_cd_m2"), std::string::npos) << loadError(floor);
  const auto typo = dir.write("d.yaml", "run:\n  adaptive_sampling: {target_log_eror: 0.1}\n");
  EXPECT_NE(loadError(typo).find("unknown key"), std::string::npos) << loadError(typo);
}

}  // namespace
}  // namespace leo::sim
