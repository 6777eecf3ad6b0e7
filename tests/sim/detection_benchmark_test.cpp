// The held-out detection benchmark: a suite's scenarios run once, scored per model; shards add up
// to one run; training data cannot take a benchmark trajectory.
#include "leo/sim/benchmarks/detection_benchmark.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "leo/core/error.h"
#include "leo/sim/datasets/dataset.h"
#include "output_compare.h"
#include "temp_dir.h"

namespace leo::sim {
namespace {
namespace fs = std::filesystem;
using leo::testing::TempDir;

const std::string kSource = LEOSIM_SOURCE_DIR;
const std::string kModel = kSource + "/assets/models/ring_filter.pt";

// Two 40 ms windows of the fly-around at 1 sample per pixel, cut into 200-event windows, one with
// the port and one without.
fs::path writeSuite(TempDir& dir, const std::string& extra_scenario_keys = "") {
  const std::string scenario =
      dir.write("fly.yaml",
                "extends: " + kSource + "/configs/scenarios/fly_around.yaml\ndetect: {events_per_window: 200}\n" + extra_scenario_keys)
          .string();
  const std::string portless = dir.write("portless.yaml", "extends: fly.yaml\nmockup: {port: {present: false}}\n").string();
  const std::string run =
      "render_rate_hz: 100, time_sampling: fixed, samples_per_pixel: 1, max_depth: 1, adaptive_sampling: {enabled: false}, diffuse_filter_radius_px: 0";
  return dir.write("suite.yaml", "benchmark:\n  name: tiny\n  model: " + kModel +
                                     "\n  scenarios:\n"
                                     "    - {name: with_port, scenario: " +
                                     scenario + ", start_s: 1.0, end_s: 1.04, " + run +
                                     "}\n"
                                     "    - {name: without_port, scenario: " +
                                     portless + ", start_s: 1.0, end_s: 1.04, " + run + "}\n");
}

nlohmann::json scoreWithoutTiming(const fs::path& file) {
  auto j = nlohmann::json::parse(leo::testing::readFile(file));
  j.erase("timing");
  return j;
}

TEST(DetectionBenchmark, TwoShardsIntoOneFolderEqualOneRunAndAScoredModelIsNotRunAgain) {
  TempDir dir;
  const DetectionBenchmarkSuite suite = loadDetectionBenchmarkSuite(writeSuite(dir));
  ASSERT_EQ(suite.scenarios.size(), 2u);
  const fs::path whole = dir.path() / "whole", sharded = dir.path() / "sharded";
  DetectionBenchmarkOptions o;
  o.threads = 2;
  const DetectionBenchmarkResult one = runDetectionBenchmark(suite, whole, o);
  EXPECT_EQ(one.scenarios_run, 2);
  ASSERT_EQ(one.scores.size(), 2u);
  EXPECT_TRUE(one.missing.empty());
  const Evaluation& with_port = one.scores[0].evaluation;
  ASSERT_GT(with_port.windows.size(), 0u);
  EXPECT_EQ(with_port.visible, with_port.windows.size());
  EXPECT_EQ(with_port.true_positives + with_port.misses(), with_port.visible);
  EXPECT_FALSE(one.scores[1].port_present);
  EXPECT_EQ(one.scores[1].evaluation.visible, 0u);

  o.shard = {1, 2};
  const DetectionBenchmarkResult second = runDetectionBenchmark(suite, sharded, o);
  EXPECT_EQ(second.scenarios_run, 1);
  EXPECT_EQ(second.missing, std::vector<std::string>{"with_port"});
  o.shard = {0, 2};
  o.threads = 1;
  const DetectionBenchmarkResult first = runDetectionBenchmark(suite, sharded, o);
  EXPECT_EQ(first.scenarios_run, 1);
  EXPECT_TRUE(first.missing.empty());

  // Same bytes but for the timing fields: the latency column and each score's timing block.
  const std::string csv = leo::testing::readFile(whole / "benchmark.csv");
  EXPECT_NE(csv.substr(0, csv.find('\n')).find("latency_ms_per_window"), std::string::npos) << csv;
  EXPECT_EQ(leo::testing::csvWithoutColumn(leo::testing::readFile(sharded / "benchmark.csv"), "latency_ms_per_window"),
            leo::testing::csvWithoutColumn(csv, "latency_ms_per_window"));
  for (const char* name : {"with_port", "without_port"}) {
    EXPECT_EQ(scoreWithoutTiming(sharded / "scores" / (std::string(name) + ".json")),
              scoreWithoutTiming(whole / "scores" / (std::string(name) + ".json")))
        << name;
    EXPECT_EQ(leo::testing::readFile(sharded / "runs" / name / "events.h5"), leo::testing::readFile(whole / "runs" / name / "events.h5"))
        << name;
  }
  const std::string md = leo::testing::readFile(whole / "benchmark.md");
  EXPECT_NE(md.find("| **pooled** |"), std::string::npos) << md;
  EXPECT_NE(md.find("ellipse IoU >= 0.6"), std::string::npos) << md;

  // Scored already with this model and rule: nothing to do. Another rule re-scores the same runs.
  o.shard = {};
  EXPECT_EQ(runDetectionBenchmark(suite, whole, o).scenarios_run, 0);
  const auto events_time = fs::last_write_time(whole / "runs/with_port/events.h5");
  o.scoring.min_ellipse_iou = 0.3;
  const DetectionBenchmarkResult loose = runDetectionBenchmark(suite, whole, o);
  EXPECT_EQ(loose.scenarios_run, 2);
  EXPECT_GE(loose.scores[0].evaluation.true_positives, with_port.true_positives);
  EXPECT_EQ(fs::last_write_time(whole / "runs/with_port/events.h5"), events_time);

  // Another detection setting in the scenario re-scores the same runs.
  dir.write("fly.yaml",
            "extends: " + kSource + "/configs/scenarios/fly_around.yaml\ndetect: {events_per_window: 200, min_marker_contrast: 3}\n");
  const DetectionBenchmarkSuite retuned = loadDetectionBenchmarkSuite(dir.path() / "suite.yaml");
  EXPECT_EQ(runDetectionBenchmark(retuned, whole, o).scenarios_run, 2);
  EXPECT_EQ(fs::last_write_time(whole / "runs/with_port/events.h5"), events_time);

  // Runs another build made: scored as they are with --reuse-runs, made again without it.
  for (const char* name : {"with_port", "without_port"}) {
    const fs::path m = whole / "runs" / name / "manifest.json";
    auto j = nlohmann::json::parse(leo::testing::readFile(m));
    j["resume_key"]["git_hash"] = "another-build";
    std::ofstream(m) << j.dump(2);
  }
  o.scoring.min_ellipse_iou = 0.5;
  o.reuse_runs = true;
  EXPECT_EQ(runDetectionBenchmark(suite, whole, o).scenarios_run, 2);
  EXPECT_EQ(fs::last_write_time(whole / "runs/with_port/events.h5"), events_time);
  EXPECT_EQ(runDetectionBenchmark(suite, whole, o).scenarios_run, 0);
  o.reuse_runs = false;
  EXPECT_EQ(runDetectionBenchmark(suite, whole, o).scenarios_run, 2);
  EXPECT_NE(fs::last_write_time(whole / "runs/with_port/events.h5"), events_time);
}

TEST(DetectionBenchmark, AHardCaseIsReportedApartWithItsApsFramesOverTheRing) {
  TempDir dir;
  const std::string scenario =
      dir.write("fly.yaml", "extends: " + kSource + "/configs/scenarios/fly_around.yaml\ndetect: {events_per_window: 200}\n").string();
  const std::string run =
      "render_rate_hz: 100, time_sampling: fixed, samples_per_pixel: 1, max_depth: 1, adaptive_sampling: {enabled: false}, "
      "diffuse_filter_radius_px: 0";
  const fs::path file = dir.write("suite.yaml", "benchmark:\n  name: tiny\n  model: " + kModel +
                                                    "\n  scenarios:\n"
                                                    "    - {name: counted, scenario: " +
                                                    scenario + ", start_s: 1.0, end_s: 1.04, " + run +
                                                    "}\n"
                                                    "    - {name: hard, hard_case: true, scenario: " +
                                                    scenario + ", start_s: 1.0, end_s: 1.12, " + run + "}\n");
  const DetectionBenchmarkSuite suite = loadDetectionBenchmarkSuite(file);
  ASSERT_EQ(suite.scenarios.size(), 2u);
  EXPECT_FALSE(suite.scenarios[0].hard_case);
  EXPECT_TRUE(suite.scenarios[1].hard_case);
  const fs::path out = dir.path() / "out";
  DetectionBenchmarkOptions o;
  o.threads = 2;
  const DetectionBenchmarkResult r = runDetectionBenchmark(suite, out, o);
  ASSERT_EQ(r.scores.size(), 2u);
  // Only the hard case has APS frames; their ring column is what its score carries.
  EXPECT_FALSE(fs::exists(out / "runs/counted/saturation.csv"));
  const auto rows = readSaturationCsv(out / "runs/hard/saturation.csv");
  const auto ring = summariseSaturation(rows, &SaturationRow::ring_saturated_percent);
  ASSERT_TRUE(ring);
  EXPECT_GE(ring->frames, 2u);
  EXPECT_FALSE(r.scores[0].aps_ring_saturation);
  ASSERT_TRUE(r.scores[1].aps_ring_saturation);
  EXPECT_EQ(r.scores[1].aps_ring_saturation->mean_percent, ring->mean_percent);
  EXPECT_EQ(r.scores[1].aps_ring_saturation->max_percent, ring->max_percent);
  // The pooled row is the counted scenario's alone; the hard case follows it, not counted.
  const std::string csv = leo::testing::readFile(out / "benchmark.csv");
  std::vector<std::string> lines;
  for (size_t at = 0, next; (next = csv.find('\n', at)) != std::string::npos; at = next + 1) lines.push_back(csv.substr(at, next - at));
  ASSERT_EQ(lines.size(), 4u) << csv;
  EXPECT_EQ(lines[1].substr(0, 8), "counted,");
  EXPECT_EQ(lines[2].substr(0, 7), "pooled,");
  EXPECT_EQ(lines[3].substr(0, 5), "hard,");
  const auto windowsOf = [](const std::string& line) { return std::stoul(line.substr(line.find(',', line.find(',') + 1) + 1)); };
  EXPECT_EQ(windowsOf(lines[2]), windowsOf(lines[1]));
  EXPECT_NE(lines[3].find(",no,"), std::string::npos) << lines[3];
  const std::string md = leo::testing::readFile(out / "benchmark.md");
  EXPECT_NE(md.find("## Hard cases (reported, not pooled)"), std::string::npos) << md;
  EXPECT_NE(md.find(fmt::format("{:.2f} / {:.2f}", ring->mean_percent, ring->max_percent)), std::string::npos) << md;
  // Scored again from its score file alone: the same.
  EXPECT_EQ(runDetectionBenchmark(suite, out, o).scenarios_run, 0);
  EXPECT_EQ(leo::testing::readFile(out / "benchmark.md"), md);
}

std::string suiteError(TempDir& dir, const std::string& body) {
  const fs::path file = dir.write("bad_suite.yaml", body);
  try {
    loadDetectionBenchmarkSuite(file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DetectionBenchmark, BadSuitesAreRefusedWithTheKeyAndWhere) {
  TempDir dir;
  const std::string fly = dir.write("fly.yaml", "extends: " + kSource + "/configs/scenarios/fly_around.yaml\n").string();
  EXPECT_NE(suiteError(dir, "benchmark: {name: x, scenarios: []}\n")
                .find(":1:33: key 'benchmark.scenarios': expected a list of at least one {name, scenario} map, got a list of 0 items"),
            std::string::npos);
  EXPECT_NE(suiteError(dir, "benchmark:\n  name: x\n  scenarios:\n    - {name: a, scenario: " + fly +
                                "}\n    - {name: a, scenario: " + fly + "}\n")
                .find(":5:14: key 'benchmark.scenarios[1].name': expected a name no other scenario uses, got a"),
            std::string::npos);
  EXPECT_NE(suiteError(dir, "benchmark:\n  name: x\n  scenarios:\n    - {name: ../up, scenario: " + fly + "}\n")
                .find(":4:14: key 'benchmark.scenarios[0].name': expected a folder name (letters, digits, '_', '-', '.'), got ../up"),
            std::string::npos);
  EXPECT_NE(suiteError(dir, "benchmark:\n  name: x\n  scenarios:\n    - {name: a, scenario: " + fly + ", spp: 4}\n")
                .find("key 'benchmark.scenarios[0].spp': unknown key"),
            std::string::npos);
  EXPECT_NE(suiteError(dir, "benchmark:\n  scenarios:\n    - {name: a, scenario: " + fly + "}\n").find("key 'benchmark.name'"),
            std::string::npos);

  // No model in the suite and none given: refused before anything runs.
  const DetectionBenchmarkSuite no_model =
      loadDetectionBenchmarkSuite(dir.write("s.yaml", "benchmark:\n  name: x\n  scenarios:\n    - {name: a, scenario: " + fly + "}\n"));
  try {
    runDetectionBenchmark(no_model, dir.path() / "out", {});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml: the suite names no model (benchmark.model); give --model"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
  DetectionBenchmarkOptions bad_model;
  bad_model.model = dir.write("junk.pt", "not a model");
  EXPECT_THROW(runDetectionBenchmark(no_model, dir.path() / "out", bad_model), InputError);
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

TEST(DetectionBenchmark, ADatasetMayNotTrainOnABenchmarkTrajectory) {
  TempDir dir;
  const fs::path suite = writeSuite(dir);
  const std::string run = "render_rate_hz: 100, time_sampling: fixed, samples_per_pixel: 1";
  // The benchmark's fly-around, reached through another file and another seed, is still refused.
  const std::string copy = dir.write("copy.yaml", "extends: " + kSource + "/configs/scenarios/fly_around.yaml\nseed: 99\n").string();
  const fs::path bad =
      dir.write("dataset.yaml", "dataset:\n  held_out: suite.yaml\n  sequences:\n    - {name: s, scenario: " + copy + ", " + run + "}\n");
  try {
    loadDatasetConfig(bad);
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("dataset.yaml:4:"), std::string::npos) << m;
    EXPECT_NE(m.find("key 'dataset.sequences[0].scenario': expected a scenario off the held-out detection benchmark ("), std::string::npos)
        << m;
    EXPECT_NE(m.find("got one that moves along the trajectory of its scenario 'with_port'"), std::string::npos) << m;
  }
  // Another motion is accepted, and `held_out: none` turns the check off.
  const std::string tilt = kSource + "/configs/scenarios/tilt_sweep.yaml";
  EXPECT_EQ(loadDatasetConfig(dir.write("ok.yaml", "dataset:\n  held_out: suite.yaml\n  sequences:\n    - {name: s, scenario: " + tilt +
                                                       ", " + run + "}\n"))
                .sequences.size(),
            1u);
  EXPECT_EQ(loadDatasetConfig(
                dir.write("off.yaml", "dataset:\n  held_out: none\n  sequences:\n    - {name: s, scenario: " + copy + ", " + run + "}\n"))
                .sequences.size(),
            1u);
}

TEST(DetectionBenchmark, TheShippedSuiteLoadsAndTheShippedDatasetsStayOffIt) {
  const DetectionBenchmarkSuite suite = loadDetectionBenchmarkSuite(kSource + "/configs/benchmarks/detection/suite.yaml");
  EXPECT_GE(suite.scenarios.size(), 20u);
  int negatives = 0;
  for (const auto& s : suite.scenarios) negatives += s.scenario->bench.port.present ? 0 : 1;
  EXPECT_GE(negatives, 4);
  ASSERT_TRUE(suite.model.has_value());
  EXPECT_TRUE(fs::exists(*suite.model));
  // Loading a shipped dataset checks it against the suite beside it (and would throw).
  for (const char* d : {"default.yaml", "ring_filter_v1.yaml"}) EXPECT_NO_THROW(loadDatasetConfig(kSource + "/configs/datasets/" + d)) << d;
}

}  // namespace
}  // namespace leo::sim
