// Options declared once (leo/core/option_archive.h): read from YAML, written to JSON, tabulated for
// configs/README.md, and the committed reference kept current.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "leo/core/error.h"
#include "leo/detect/pipeline.h"
#include "leo/sim/config/config_node.h"
#include "leo/sim/config/config_reference.h"
#include "leo/sim/config/option_json.h"
#include "leo/sim/config/option_reader.h"
#include "leo/sim/config/option_table.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/run/run_manifest.h"
#include "temp_dir.h"

namespace leo::sim {
namespace {
using leo::testing::TempDir;

struct Inner {
  int count = 3;
  void check() const {
    if (count < 1) throw OptionError("count", "an integer >= 1", std::to_string(count));
  }
  template <class Archive>
  void visit(Archive& a) {
    a("count", count, "how many");
  }
};

struct Flat {
  float gain = 0.5f;
  template <class Archive>
  void visit(Archive& a) {
    a("gain", gain, "a float");
  }
};

struct Outer {
  enum class Mode { kFast, kSlow };
  bool on = true;
  double length_m = 1.5;
  std::uint64_t seed = 7;
  std::string name = "bench";
  Mode mode = Mode::kFast;
  Inner inner;
  Flat flat;
  template <class Archive>
  void visit(Archive& a) {
    a("on", on, "a flag");
    a("length_m", length_m, "a length");
    a("seed", seed, "a seed");
    a("name", name, "a name");
    a.choice("mode", mode, {{"fast", Mode::kFast}, {"slow", Mode::kSlow}}, "a mode");
    a.section("inner", inner, "a nested map");
    a.inlined(flat);
  }
};

Outer readOuter(const std::filesystem::path& file) {
  const ConfigNodePtr root = loadConfigFile(file);
  ConfigReader r(*root, "");
  Outer o;
  readOptions(r, o);
  rejectUnusedKeys(*root);
  return o;
}

std::string readError(const std::filesystem::path& file) {
  try {
    readOuter(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(OptionArchive, ReadsEveryKindOfFieldOverTheDefaults) {
  TempDir dir;
  const Outer defaults = readOuter(dir.write("empty.yaml", "{}\n"));
  EXPECT_TRUE(defaults.on);
  EXPECT_EQ(defaults.inner.count, 3);
  const Outer o = readOuter(
      dir.write("o.yaml", "on: false\nlength_m: 2.25\nseed: 12345678901\nname: other\nmode: slow\ninner: {count: 9}\ngain: 0.25\n"));
  EXPECT_FALSE(o.on);
  EXPECT_DOUBLE_EQ(o.length_m, 2.25);
  EXPECT_EQ(o.seed, 12345678901u);
  EXPECT_EQ(o.name, "other");
  EXPECT_EQ(o.mode, Outer::Mode::kSlow);
  EXPECT_EQ(o.inner.count, 9);
  EXPECT_FLOAT_EQ(o.flat.gain, 0.25f);
}

TEST(OptionArchive, BadValuesNameTheirFileLineAndKey) {
  TempDir dir;
  const auto a = dir.write("a.yaml", "inner:\n  count: 0\n");
  EXPECT_EQ(readError(a), a.string() + ":2:10: key 'inner.count': expected an integer >= 1, got 0");
  const auto b = dir.write("b.yaml", "mode: medium\n");
  EXPECT_EQ(readError(b), b.string() + ":1:7: key 'mode': expected one of fast, slow, got medium");
  const auto c = dir.write("c.yaml", "inner: {cuont: 2}\n");
  EXPECT_EQ(readError(c), c.string() + ":1:9: key 'inner.cuont': unknown key (expected one of: count)");
}

TEST(OptionArchive, JsonRecordsEveryValueAndReadsBackTheSame) {
  Outer o;
  o.length_m = 0.125, o.mode = Outer::Mode::kSlow, o.inner.count = 4, o.flat.gain = 0.75f;
  const nlohmann::json j = optionsJson(o);
  EXPECT_EQ(j.at("mode"), "slow");
  EXPECT_EQ(j.at("inner").at("count"), 4);
  EXPECT_EQ(j.at("gain"), 0.75);
  EXPECT_EQ(j.size(), 7u);  // six keys and the inlined one
  // JSON is YAML: the manifest's record, read as a config, gives the same options.
  TempDir dir;
  const Outer back = readOuter(dir.write("back.yaml", j.dump()));
  EXPECT_EQ(optionsJson(back), j);
}

TEST(OptionArchive, TableListsKeysDefaultsAndChoices) {
  const std::string table = optionTable(Outer{});
  EXPECT_NE(table.find("| `length_m` | 1.5 | a length |\n"), std::string::npos) << table;
  EXPECT_NE(table.find("| `mode` | `fast` | a mode: `fast`, `slow` |\n"), std::string::npos) << table;
  EXPECT_NE(table.find("| `inner.count` | 3 | how many |\n"), std::string::npos) << table;
  EXPECT_NE(table.find("| `gain` | 0.5 | a float |\n"), std::string::npos) << table;
  EXPECT_NE(table.find("| `name` | `bench` | a name |\n"), std::string::npos) << table;
}

// A key in other units than its field, vectors of numbers, and an optional vector.
struct Geometric {
  double angle_rad = M_PI / 2;
  Eigen::Vector3d offset_m{0.0, 0.5, 1.0};
  Eigen::Vector2d turns_rad{M_PI, M_PI / 4};
  std::optional<Eigen::Vector2d> centre_px;
  std::array<double, 3> angles_deg{{90.0, 210.0, 330.0}};
  template <class Archive>
  void visit(Archive& a) {
    a.scaled("angle_deg", angle_rad, M_PI / 180.0, "an angle");
    a("offset_m", offset_m, "a vector");
    a.scaled("turns_deg", turns_rad, M_PI / 180.0, "two angles");
    a("centre_px", centre_px, "absent: the middle");
    a("angles_deg", angles_deg, "three numbers");
  }
};

TEST(OptionArchive, ScaledKeysVectorsAndOptionalsReadWriteAndTabulate) {
  TempDir dir;
  const auto read = [&](const std::string& name, const std::string& text) {
    const ConfigNodePtr root = loadConfigFile(dir.write(name, text));
    ConfigReader r(*root, "");
    Geometric g;
    readOptions(r, g);
    rejectUnusedKeys(*root);
    return g;
  };
  const Geometric d = read("d.yaml", "{}\n");
  EXPECT_EQ(d.angle_rad, M_PI / 2);  // the default survives the round trip through degrees exactly
  EXPECT_FALSE(d.centre_px.has_value());
  const Geometric g =
      read("g.yaml", "angle_deg: 45\noffset_m: [1, 2, 3]\nturns_deg: [180, 90]\ncentre_px: [10.5, 20]\nangles_deg: [0, 120, 240]\n");
  EXPECT_EQ(g.angle_rad, 45 * (M_PI / 180.0));
  EXPECT_EQ(g.offset_m, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(g.turns_rad, Eigen::Vector2d(M_PI, 90 * (M_PI / 180.0)));
  ASSERT_TRUE(g.centre_px.has_value());
  EXPECT_EQ(*g.centre_px, Eigen::Vector2d(10.5, 20));
  EXPECT_EQ(g.angles_deg[1], 120.0);
  const nlohmann::json j = optionsJson(g);
  EXPECT_EQ(j.at("angle_deg"), 45.0);
  EXPECT_EQ(j.at("turns_deg"), nlohmann::json::array({180.0, 90.0}));
  EXPECT_EQ(j.at("centre_px"), nlohmann::json::array({10.5, 20.0}));
  EXPECT_EQ(optionsJson(read("back.yaml", j.dump())), j);
  EXPECT_FALSE(optionsJson(d).contains("centre_px"));
  const std::string table = optionTable(Geometric{});
  EXPECT_NE(table.find("| `angle_deg` | 90 | an angle |\n"), std::string::npos) << table;
  EXPECT_NE(table.find("| `offset_m` | `[0, 0.5, 1]` | a vector |\n"), std::string::npos) << table;
  EXPECT_NE(table.find("| `turns_deg` | `[180, 45]` | two angles |\n"), std::string::npos) << table;
  EXPECT_NE(table.find("| `centre_px` |  | absent: the middle |\n"), std::string::npos) << table;
  EXPECT_NE(table.find("| `angles_deg` | `[90, 210, 330]` | three numbers |\n"), std::string::npos) << table;
  const auto bad = dir.write("bad.yaml", "offset_m: [1, 2]\n");
  try {
    read("bad.yaml", "offset_m: [1, 2]\n");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), bad.string() + ":1:11: key 'offset_m': expected a list of 3 numbers, got a list of 2 items");
  }
}

TEST(OptionArchive, ManifestListsTheBenchValuesUsed) {
  TempDir dir;
  const Scenario s = loadScenario(dir.write("s.yaml",
                                            "camera: {lens: 12mm, pixel_pitch_um: 9}\nrobot: {limits: {speed_deg_s: 90}, albedo: 0.4}\n"
                                            "mockup: {port: {ring_radius_m: 0.12}}\n"));
  const nlohmann::json j = scenarioOptionsJson(s);
  EXPECT_EQ(j.at("camera").at("lens"), "12mm");
  EXPECT_EQ(j.at("camera").at("focal_length_mm"), 12.0);  // from the preset
  EXPECT_EQ(j.at("camera").at("pixel_pitch_um"), 9.0);
  EXPECT_EQ(j.at("camera").at("distortion").at("k1"), 0.0);
  EXPECT_EQ(j.at("robot").at("limits").at("speed_deg_s"), 90.0);
  EXPECT_EQ(j.at("robot").at("home_joints_deg").size(), 6u);
  EXPECT_EQ(j.at("robot").at("albedo"), 0.4);
  EXPECT_EQ(j.at("mockup").at("port").at("ring_radius_m"), 0.12);
  EXPECT_EQ(j.at("mockup").at("port").at("marker_angles_deg"), nlohmann::json::array({90.0, 210.0, 330.0}));
  EXPECT_DOUBLE_EQ(s.bench.camera.pixel_pitch_m, 9e-6);
}

TEST(OptionArchive, ManifestListsTheLightsAsStatedAndReadsBack) {
  TempDir dir;
  const Scenario s =
      loadScenario(dir.write("s.yaml",
                             "lights:\n"
                             "  sun: {illuminance_lux: 90000, distance_m: 2.0}\n"
                             "  earthshine: {panels: {a: {illuminance_lux: 2500, cct_k: 9000}, b: {flux_lm: 40, width_m: 0.2},\n"
                             "                        c: {luminance_cd_m2: 12, enabled: false}}}\n"
                             "  colocated: {flux_lm: 200, beam_angle_deg: 40}\n"));
  const nlohmann::json j = scenarioOptionsJson(s);
  const nlohmann::json& l = j.at("lights");
  EXPECT_EQ(l.at("sun").at("illuminance_lux"), 90000.0);
  EXPECT_EQ(l.at("sun").at("distance_m"), 2.0);
  EXPECT_EQ(l.at("sun").at("aperture_radius_m"), 0.3);  // the lamp's default, recorded
  EXPECT_EQ(l.at("earthshine").at("panels").at("a").at("illuminance_lux"), 2500.0);
  EXPECT_FALSE(l.at("earthshine").at("panels").at("a").contains("luminance_cd_m2"));
  EXPECT_EQ(l.at("earthshine").at("panels").at("b").at("flux_lm"), 40.0);
  EXPECT_EQ(l.at("earthshine").at("panels").at("b").at("width_m"), 0.2);
  EXPECT_FALSE(l.at("earthshine").at("panels").contains("c"));  // disabled: not part of the run
  EXPECT_EQ(l.at("colocated").at("flux_lm"), 200.0);
  EXPECT_FALSE(l.at("colocated").contains("intensity_cd"));
  EXPECT_EQ(l.at("colocated").at("offset_from_cam_m"), nlohmann::json::array({0.08, 0.0, 0.0}));
  // Stated, not converted: render resolves the panel's lux to the luminance that gives it.
  const render::PanelDesc& a = s.lighting.earthshine[0].panel;
  EXPECT_EQ(a.emission.value, 2500.0);
  EXPECT_EQ(a.luminanceCdM2(), render::panelLuminanceForIlluminance(a, s.lighting.work_area_world, a.emission.probe_normal_world, 2500.0));
  // Written back as a scenario's lights, the record loads to the same lights; a colour to the last
  // bit or so (the tint is normalised to unit luminance again on reading).
  const Scenario back = loadScenario(dir.write("back.yaml", nlohmann::json{{"lights", l}}.dump()));
  nlohmann::json again = scenarioOptionsJson(back).at("lights"), expected = l;
  for (nlohmann::json* lights : {&again, &expected}) {
    nlohmann::json& tint = lights->at("earthshine").at("panels").at("a").at("tint_rgb");
    EXPECT_NEAR(tint[2].get<double>(), l.at("earthshine").at("panels").at("a").at("tint_rgb")[2].get<double>(), 1e-14);
    tint = nullptr;
  }
  EXPECT_EQ(again, expected);
  EXPECT_NEAR(back.lighting.earthshine[0].panel.luminanceCdM2(), a.luminanceCdM2(), 1e-12 * a.luminanceCdM2());
}

TEST(OptionArchive, DetectionKeysAreTheDocumentedOnes) {
  const nlohmann::json j = optionsJson(detect::DetectionOptions{});
  for (const char* key : {"window", "events_per_window", "window_s", "min_events", "binarise_threshold", "min_skeleton_px", "use_markers",
                          "min_marker_contrast", "track_roi", "roi_scale", "roi_margin_px"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j.at("ransac").at("coverage_sectors"), 24);
  EXPECT_EQ(j.at("refine").at("min_support"), 0.35);
  EXPECT_EQ(j.at("tracker").at("gate_position_m"), 0.12);
  EXPECT_FALSE(j.at("ransac").contains("seed"));  // the scenario's seed, not a key
}

TEST(OptionArchive, ManifestListsTheSensorAndDetectionValuesUsed) {
  TempDir dir;
  const Scenario s = loadScenario(dir.write("s.yaml",
                                            "seed: 4\nsensor: {dvs: {threshold_on: 0.3}, aps: {enabled: false, adc_bits: 12}}\n"
                                            "detect: {ransac: {min_inliers: 40}}\n"));
  const nlohmann::json j = scenarioOptionsJson(s);
  EXPECT_EQ(j.at("sensor").at("dvs").at("threshold_on"), 0.3);
  EXPECT_EQ(j.at("sensor").at("dvs").at("threshold_off"), 0.2);  // a default, recorded too
  EXPECT_EQ(j.at("sensor").at("aps").at("enabled"), false);
  EXPECT_EQ(j.at("sensor").at("aps").at("adc_bits"), 12);
  EXPECT_EQ(j.at("sensor").at("optics").at("transmission"), 0.9);
  EXPECT_EQ(j.at("detect").at("ransac").at("min_inliers"), 40);
  EXPECT_FALSE(j.at("sensor").at("dvs").contains("seed"));  // the scenario's, not a key
  // The record, written back as a scenario's sections, loads to the same options.
  nlohmann::json doc = j;
  const Scenario back = loadScenario(dir.write("back.yaml", doc.dump()));
  EXPECT_EQ(scenarioOptionsJson(back), j);
}

TEST(OptionArchive, RunOptionsRecordedAndReadBack) {
  RunOptions o;
  o.sampling.adaptive = true, o.sampler = render::SamplerKind::kIndependent, o.event_formats = {"npy", "txt"};
  o.adaptive_sampling.max_samples_per_pixel = 64;
  const nlohmann::json j = optionsJson(o);
  EXPECT_EQ(j.at("time_sampling"), "adaptive");
  EXPECT_EQ(j.at("sampler"), "independent");
  EXPECT_EQ(j.at("light_sampling"), "estimated");  // the default, recorded as well
  EXPECT_EQ(j.at("event_formats"), nlohmann::json::array({"npy", "txt"}));
  EXPECT_EQ(j.at("adaptive_sampling").at("max_samples_per_pixel"), 64);
  EXPECT_EQ(j.at("adaptive_sampling").at("log_floor_cd_m2"), 0.0);  // the DVS's dark level
  EXPECT_FALSE(j.contains("threads") || j.contains("force"));       // the command line's
  TempDir dir;
  const Scenario s = loadScenario(dir.write("s.yaml", nlohmann::json{{"run", j}}.dump()));
  EXPECT_EQ(optionsJson(s.run), j);
  const std::string off = optionsJson(loadScenario(dir.write("off.yaml", "run: {adaptive_sampling: {enabled: false}}\n")).run).dump();
  EXPECT_NE(off.find("\"enabled\":false"), std::string::npos) << off;
}

TEST(ConfigReference, CommittedReadmeIsCurrent) {
  const std::string file = std::string(LEOSIM_SOURCE_DIR) + "/configs/README.md";
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  ASSERT_FALSE(text.str().empty()) << file;
  EXPECT_EQ(withConfigReferenceTables(text.str(), file), text.str())
      << "configs/README.md is stale: run `leosim config-reference --write` and commit it";
  for (const std::string& section : configReferenceSections())
    EXPECT_NE(text.str().find("<!-- keys: " + section + " -->"), std::string::npos) << section << " has no table in " << file;
}

TEST(ConfigReference, BadMarkersNameTheirLine) {
  auto error = [](const std::string& text) {
    try {
      withConfigReferenceTables(text, "R.md");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(
      error("# x\n<!-- keys: sensors -->\n<!-- end keys -->\n"),
      "R.md:2: no generated key table for section 'sensors' (expected one of: camera, robot, mockup.port, mockup.look, mockup.augmentation.panels.NAME, trajectory, "
      "trajectory.approach, trajectory.fly_around, trajectory.tilt_sweep, trajectory.slow_drift, trajectory.random, room, lights.sun, lights.earthshine.panels.NAME, "
      "lights.colocated, sensor, run, detect, study)");
  EXPECT_EQ(error("<!-- keys: detect -->\n| old |\n"), "R.md:1: a key table opened here is not closed ('<!-- end keys -->')");
  EXPECT_EQ(error("text\n<!-- end keys -->\n"), "R.md:2: '<!-- end keys -->' without a '<!-- keys: SECTION -->' before it");
  EXPECT_EQ(error("<!-- keys: detect -->\n<!-- keys: detect -->\n"), "R.md:2: a key table opened at line 1 is not closed before this one");
  const std::string filled = withConfigReferenceTables("a\n<!-- keys: detect -->\n| stale |\n<!-- end keys -->\nb\n", "R.md");
  EXPECT_EQ(filled, "a\n<!-- keys: detect -->\n" + configReferenceTable("detect") + "<!-- end keys -->\nb\n");
}

}  // namespace
}  // namespace leo::sim
