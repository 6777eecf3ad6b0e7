// Randomised training sequences: pure functions of (seed, index), inside their ranges, reachable,
// with the stated share of port-less ones, and built in shards like listed ones.
#include "leo/sim/datasets/dataset_draws.h"

#include <gtest/gtest.h>

#include <chrono>
#include <numeric>
#include <set>

#include "leo/core/error.h"
#include "leo/detect/training_set.h"
#include "leo/sim/datasets/dataset.h"
#include "temp_dir.h"

namespace leo::sim {
namespace {
namespace fs = std::filesystem;
using leo::testing::TempDir;

const std::string kSource = LEOSIM_SOURCE_DIR;

void expectWithin(double v, double lo, double hi, const std::string& what) {
  EXPECT_GE(v, lo) << what;
  EXPECT_LE(v, hi) << what;
}

std::string randomBlock(int count, const std::string& extra = "") {
  return "  random_sequences:\n    count: " + std::to_string(count) + "\n    seed: 5\n    scenario: " + kSource +
         "/configs/datasets/bases/random.yaml\n    duration_s: 0.04\n    time_sampling: fixed\n    render_rate_hz: 100\n"
         "    samples_per_pixel: 1\n    max_depth: 1\n    events_per_window: [2000, 3000]\n" +
         extra;
}

TEST(DatasetDraws, SequencesArePureFunctionsOfSeedAndIndexAndStayInTheirRanges) {
  TempDir dir;
  const DatasetConfig c =
      loadDatasetConfig(dir.write("d.yaml", "dataset:\n  held_out: none\n" + randomBlock(40, "    port_absent_fraction: 0.2\n")));
  ASSERT_TRUE(c.random);
  EXPECT_EQ(c.sequenceCount(), 40);
  int absent = 0, suns = 0, augmented = 0, crinkled = 0;
  for (int k = 0; k < c.sequenceCount(); ++k) {
    const DatasetSequence a = c.sequence(k), b = c.sequence(k);
    EXPECT_EQ(a.name, c.sequenceName(k));
    EXPECT_EQ(a.scenario->variant, b.scenario->variant) << k;  // every draw is in it
    const Scenario& s = *a.scenario;
    ASSERT_TRUE(s.trajectory);
    EXPECT_NEAR(a.run.end_s - a.run.start_s, 0.04, 1e-12);
    EXPECT_GE(a.run.start_s, s.trajectory->startTime());
    EXPECT_LE(a.run.end_s, s.trajectory->endTime() + 1e-12);
    EXPECT_GE(a.events_per_window, 2000);
    EXPECT_LE(a.events_per_window, 3000);
    EXPECT_GE(s.dvs.threshold_on, 0.15);
    EXPECT_LE(s.dvs.threshold_off, 0.30);
    EXPECT_GE(s.dvs.leak_rate_hz, 0.003);
    EXPECT_LE(s.dvs.shot_noise_rate_hz, 0.005);
    if (s.lighting.sun) {
      ++suns;
      EXPECT_GE(s.lighting.sun->illuminance_lux, 80000.0);
      EXPECT_LE(s.lighting.sun->illuminance_lux, 140000.0);
      EXPECT_LE(s.lighting.sun->direction_to_sun_world.z(), std::sin(40.0 * M_PI / 180.0) + 1e-9);
    }
    absent += s.bench.port.present ? 0 : 1;
    augmented += s.look.augmentation.panel.empty() || s.look.augmentation.panel == "none" ? 0 : 1;
    crinkled += s.look.model ? 1 : 0;
    // The ring follows the drawn trajectory inside the box the config names.
    const Eigen::Vector3d t = s.camFromRingAt(0.5 * (a.run.start_s + a.run.end_s)).translation();
    EXPECT_GT(t.z(), 0.40);
    EXPECT_LT(t.z(), 0.92);
  }
  EXPECT_EQ(absent, 8);  // 40 × 0.2
  EXPECT_GT(suns, 10);
  EXPECT_LT(suns, 40);
  EXPECT_GT(augmented, 4);
  EXPECT_GT(crinkled, 2);
  // Another seed, other sequences.
  const DatasetConfig other = loadDatasetConfig(dir.write(
      "e.yaml", "dataset:\n  held_out: none\n" + [] {
        std::string b = randomBlock(40);
        return b.replace(b.find("seed: 5"), 7, "seed: 6");
      }()));
  EXPECT_NE(other.sequence(0).scenario->variant, c.sequence(0).scenario->variant);
}

TEST(DatasetDraws, ADrawnDatasetBuildsInShardsToTheSameBytesAndDrawsItsWindowSizes) {
  TempDir dir;
  const DatasetConfig c = loadDatasetConfig(dir.write("d.yaml", "dataset:\n  held_out: none\n" + randomBlock(2)));
  const fs::path whole = dir.path() / "whole", sharded = dir.path() / "sharded";
  const DatasetBuildResult one = buildDataset(c, whole, 2);
  EXPECT_EQ(one.sequences_built, 2);
  ASSERT_GT(one.samples, 0);
  buildDataset(c, sharded, 1, {1, 2});
  const DatasetBuildResult last = buildDataset(c, sharded, 2, {0, 2});
  EXPECT_TRUE(last.missing.empty());
  EXPECT_EQ(leo::testing::readFile(sharded / "samples.csv"), leo::testing::readFile(whole / "samples.csv"));
  // Each window holds the sequence's own drawn number of events.
  const auto samples = detect::readTrainingSet(whole);
  for (const auto& s : samples) {
    double events = 0.0;
    for (float v : s.histogram) events += static_cast<double>(v);
    int k = 0;
    while (c.sequenceName(k) != s.sequence) ++k;
    EXPECT_NEAR(events, c.sequence(k).events_per_window, 1e-3) << s.sequence;
  }
}

TEST(DatasetDraws, MoreSensorDrawsAddWindowsFromTheSameFramesAndLeaveTheFirstDrawAlone) {
  TempDir dir;
  const std::string noise = "    dvs: {shot_noise_rate_hz: [1, 100], jitter_s: [0.00001, 0.0001]}\n";
  const DatasetConfig one = loadDatasetConfig(dir.write("one.yaml", "dataset:\n  held_out: none\n" + randomBlock(8, noise)));
  const DatasetConfig three =
      loadDatasetConfig(dir.write("three.yaml", "dataset:\n  held_out: none\n" + randomBlock(8, noise + "    sensor_draws: 3\n")));
  for (int k = 0; k < 8; ++k) {
    const DatasetSequence a = one.sequence(k), b = three.sequence(k);
    EXPECT_EQ(a.scenario->variant, b.scenario->variant) << k;  // the sequence's own draw is as it was
    EXPECT_TRUE(a.more_sensor_draws.empty());
    ASSERT_EQ(b.more_sensor_draws.size(), 2u);
    std::set<std::uint64_t> seeds{b.scenario->dvs.seed};
    for (const SensorDraw& d : b.more_sensor_draws) {
      seeds.insert(d.dvs.seed);
      expectWithin(d.dvs.threshold_on, 0.15, 0.30, "threshold_on");
      expectWithin(d.dvs.threshold_off, 0.15, 0.30, "threshold_off");
      expectWithin(d.dvs.shot_noise_rate_hz, 1.0, 100.0, "shot_noise_rate_hz");
      expectWithin(d.dvs.jitter_s, 0.00001, 0.0001, "jitter_s");
      expectWithin(d.events_per_window, 2000, 3000, "events_per_window");
      EXPECT_EQ(d.dvs.width, b.scenario->dvs.width);
    }
    EXPECT_EQ(seeds.size(), 3u);
  }
  // A quieter set beside them: its draws follow, in its own ranges, and leave the others as drawn.
  const DatasetConfig quiet = loadDatasetConfig(dir.write(
      "quiet.yaml",
      "dataset:\n  held_out: none\n" + randomBlock(8, noise + "    sensor_draws: 3\n    more_sensors:\n"
                                                              "      - {draws: 2, dvs: {shot_noise_rate_hz: [0.0003, 0.005]}}\n")));
  EXPECT_EQ(quiet.random->totalSensorDraws(), 5);
  for (int k = 0; k < 8; ++k) {
    const DatasetSequence a = three.sequence(k), b = quiet.sequence(k);
    EXPECT_EQ(a.scenario->variant, b.scenario->variant) << k;
    ASSERT_EQ(b.more_sensor_draws.size(), 4u);
    for (int j = 0; j < 2; ++j) {
      EXPECT_EQ(b.more_sensor_draws[j].dvs.seed, a.more_sensor_draws[j].dvs.seed) << k;
      EXPECT_EQ(b.more_sensor_draws[j].dvs.shot_noise_rate_hz, a.more_sensor_draws[j].dvs.shot_noise_rate_hz) << k;
    }
    for (int j = 2; j < 4; ++j) {
      const SensorDraw& d = b.more_sensor_draws[static_cast<size_t>(j)];
      expectWithin(d.dvs.shot_noise_rate_hz, 0.0003, 0.005, "quiet shot_noise_rate_hz");
      expectWithin(d.dvs.jitter_s, 0.00001, 0.0001, "jitter_s, the main range where the set gives none");
      EXPECT_NE(d.describe.find("(more_sensors[0])"), std::string::npos) << d.describe;
    }
  }
  const fs::path single = dir.path() / "single", tripled = dir.path() / "tripled", serial = dir.path() / "serial";
  const DatasetShard first{0, 8};  // sequence 0 alone
  const DatasetBuildResult r1 = buildDataset(one, single, 2, first);
  const DatasetBuildResult r3 = buildDataset(three, tripled, 2, first);
  EXPECT_FALSE(fs::exists(tripled / "sequences/random_00000/frames"));  // gone once every draw is in
  // The first draw's windows come first, as the single build's; the others follow, each window holding
  // its own draw's number of events.
  const auto a = detect::readTrainingSet(single), b = detect::readTrainingSet(tripled);
  ASSERT_GT(r1.samples, 0);
  EXPECT_GT(r3.samples, r1.samples);
  {
    const DatasetSequence seq = three.sequence(0);
    std::vector<double> a_sums, b_sums;
    for (const auto& s : a)
      if (s.sequence == seq.name) a_sums.push_back(std::accumulate(s.histogram.begin(), s.histogram.end(), 0.0));
    for (const auto& s : b)
      if (s.sequence == seq.name) b_sums.push_back(std::accumulate(s.histogram.begin(), s.histogram.end(), 0.0));
    ASSERT_GE(b_sums.size(), a_sums.size() + 2);
    EXPECT_TRUE(std::equal(a_sums.begin(), a_sums.end(), b_sums.begin())) << seq.name;
    std::set<long> per_window, drawn;
    for (std::size_t i = a_sums.size(); i < b_sums.size(); ++i) per_window.insert(std::lround(b_sums[i]));
    for (const SensorDraw& d : seq.more_sensor_draws) drawn.insert(d.events_per_window);
    EXPECT_EQ(per_window, drawn) << seq.name;
  }
  // The same bytes whatever the thread count.
  buildDataset(three, serial, 1, first);
  EXPECT_EQ(leo::testing::readFile(serial / "samples.csv"), leo::testing::readFile(tripled / "samples.csv"));
  int width = 0, height = 0;
  const std::string last = detect::readTrainingIndex(tripled / "samples.csv", &width, &height).back().file;
  EXPECT_EQ(leo::testing::readFile(serial / last), leo::testing::readFile(tripled / last));
}

std::string drawError(TempDir& dir, const std::string& extra) {
  try {
    loadDatasetConfig(dir.write("bad.yaml", "dataset:\n  held_out: none\n" + randomBlock(4, extra)));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DatasetDraws, BiasDependentParametersAreDrawnOnlyWhereGivenAndLeaveTheOtherDrawsAlone) {
  TempDir dir;
  const DatasetConfig plain = loadDatasetConfig(dir.write("a.yaml", "dataset:\n  held_out: none\n" + randomBlock(24)));
  const DatasetConfig biased = loadDatasetConfig(dir.write(
      "b.yaml",
      "dataset:\n  held_out: none\n" + randomBlock(24,
                                                   "    dvs: {refractory_s: [0.00001, 0.001], reference_photocurrent_fa: [1000, 100000], "
                                                   "jitter_s: [0.00001, 0.0001]}\n")));
  const DatasetConfig more = loadDatasetConfig(dir.write(
      "c.yaml",
      "dataset:\n  held_out: none\n" + randomBlock(24,
                                                   "    dvs: {refractory_s: [0.00001, 0.001], reference_photocurrent_fa: [1000, 100000], "
                                                   "jitter_s: [0.00001, 0.0001], cutoff_hz: [100, 1000], threshold_sigma: [0.01, 0.06], "
                                                   "latency_s: [0.00001, 0.0001]}\n")));
  const Scenario base = loadScenario(kSource + "/configs/datasets/bases/random.yaml");
  int refractory_below_middle = 0;
  for (int k = 0; k < 24; ++k) {
    const DatasetSequence plain_k = plain.sequence(k), biased_k = biased.sequence(k), more_k = more.sequence(k);  // they own the scenarios
    const Scenario& a = *plain_k.scenario;
    const Scenario& b = *biased_k.scenario;
    const Scenario& m = *more_k.scenario;
    EXPECT_EQ(a.dvs.refractory_s, base.dvs.refractory_s) << k;  // not drawn without a range
    EXPECT_EQ(a.dvs.jitter_s, base.dvs.jitter_s) << k;
    EXPECT_EQ(b.dvs.cutoff_hz, base.dvs.cutoff_hz) << k;
    EXPECT_EQ(b.dvs.latency_s, base.dvs.latency_s) << k;
    // The later ranges leave the earlier draws as they were, and stay in their own.
    EXPECT_EQ(m.dvs.refractory_s, b.dvs.refractory_s) << k;
    EXPECT_EQ(m.dvs.jitter_s, b.dvs.jitter_s) << k;
    EXPECT_EQ(m.dvs.threshold_on, b.dvs.threshold_on) << k;
    expectWithin(m.dvs.cutoff_hz, 100.0, 1000.0, "cutoff_hz");
    expectWithin(m.dvs.threshold_sigma, 0.01, 0.06, "threshold_sigma");
    expectWithin(m.dvs.latency_s, 0.00001, 0.0001, "latency_s");
    // The draws both configs make are the same draws.
    EXPECT_EQ(a.dvs.threshold_on, b.dvs.threshold_on) << k;
    EXPECT_EQ(a.dvs.shot_noise_rate_hz, b.dvs.shot_noise_rate_hz) << k;
    EXPECT_EQ(a.seed, b.seed) << k;
    EXPECT_GE(b.dvs.refractory_s, 0.00001);
    EXPECT_LE(b.dvs.refractory_s, 0.001);
    EXPECT_GE(b.dvs.reference_photocurrent_fa, 1000.0);
    EXPECT_LE(b.dvs.reference_photocurrent_fa, 100000.0);
    EXPECT_GE(b.dvs.jitter_s, 0.00001);
    EXPECT_LE(b.dvs.jitter_s, 0.0001);
    refractory_below_middle += b.dvs.refractory_s < 0.0001 ? 1 : 0;  // the log-middle of the range
    EXPECT_NE(b.variant, a.variant) << k;
  }
  // Log-uniform: about half below the geometric middle (binomial(24, ½): 5..19 in 99.7 %).
  EXPECT_GE(refractory_below_middle, 5);
  EXPECT_LE(refractory_below_middle, 19);
  EXPECT_NE(drawError(dir, "    dvs: {jitter_s: [0.1, 0.2]}\n")
                .find("key 'dataset.random_sequences.dvs.jitter_s': expected [lo, hi] with 0 <= lo <= hi <= 0.01"),
            std::string::npos);
}

TEST(DatasetDraws, BadRangesAreRefusedWithTheKeyAndWhere) {
  TempDir dir;
  struct Case {
    std::string yaml, message;
  };
  for (const Case& c :
       {Case{"    port_absent_fraction: 1.5\n",
             "key 'dataset.random_sequences.port_absent_fraction': expected a probability in [0, 1], got 1.5"},
        Case{"    earthshine_scale: [2, 1]\n",
             "key 'dataset.random_sequences.earthshine_scale': expected [lo, hi] with 0 <= lo <= hi <= 100"},
        Case{"    dvs: {threshold: [0.1]}\n", "key 'dataset.random_sequences.dvs.threshold': expected [lo, hi] with 0.01 <= lo <= hi <= 2"},
        Case{"    augmentation: {panels: [velvet]}\n",
             "key 'dataset.random_sequences.augmentation.panels': expected panels the base scene describes"},
        Case{"    augmentation: {placements: [on_top]}\n",
             "key 'dataset.random_sequences.augmentation.placements': expected a list of around_port, replace_mylar"},
        Case{"    crinkled_mylar: {seeds: 0}\n", "key 'dataset.random_sequences.crinkled_mylar.seeds': expected an integer in 1..1000"},
        Case{"    trajectory: {speed_m_s: [0, 0.1]}\n",
             "key 'dataset.random_sequences.trajectory.speed_m_s': expected [lo, hi] with 0.0001 <= lo"},
        Case{"    sensor_draws: 0\n", "key 'dataset.random_sequences.sensor_draws': expected an integer in 1..16"},
        Case{"    sensor_draws: 8\n    more_sensors: [{draws: 9}]\n",
             "key 'dataset.random_sequences.more_sensors[0].draws': expected at most 16 sensor draws a sequence in all"},
        Case{"    more_sensors: [{draws: 1, dvs: {leak_rate_hz: [2, 1]}}]\n",
             "key 'dataset.random_sequences.more_sensors[0].dvs.leak_rate_hz': expected [lo, hi] with 0 <= lo <= hi <= 100"},
        Case{"    sun: {probablity: 0.5}\n", "key 'dataset.random_sequences.sun.probablity': unknown key"}}) {
    const std::string m = drawError(dir, c.yaml);
    EXPECT_NE(m.find("bad.yaml:"), std::string::npos) << m;
    EXPECT_NE(m.find(c.message), std::string::npos) << c.yaml << m;
  }
  const std::string no_count = drawError(dir, "");
  EXPECT_EQ(no_count, "no error");
  try {
    loadDatasetConfig(dir.write("zero.yaml", "dataset:\n  held_out: none\n  random_sequences: {count: 0}\n"));
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'dataset.random_sequences.count': expected an integer in 1..1000000, got 0"),
              std::string::npos)
        << e.what();
  }
}

TEST(DatasetDraws, NegativesKeepTheirShareInEveryShard) {
  // The shipped set: 1,500 draws, 15 % without the port, built in shards of 1/60 (25 draws each)
  // and a model may be trained on a few shards only.
  int total = 0;
  for (int i = 0; i < 1500; ++i) total += drawIsPortAbsent(i, 0.15);
  EXPECT_NEAR(total, 225, 2);
  for (const int shards : {60, 8, 7, 3})
    for (int k = 0; k < shards; ++k) {
      int absent = 0, draws = 0;
      for (int i = k; i < 1500; i += shards, ++draws) absent += drawIsPortAbsent(i, 0.15);
      EXPECT_NEAR(absent, 0.15 * draws, 2.0 + 0.025 * draws) << "shard " << k << "/" << shards;
    }
  for (int start = 0; start < 1480; start += 20) {
    int absent = 0;
    for (int i = start; i < start + 20; ++i) absent += drawIsPortAbsent(i, 0.15);
    EXPECT_NEAR(absent, 3, 1) << "draws " << start << "..";
  }
  EXPECT_FALSE(drawIsPortAbsent(7, 0.0));
  EXPECT_TRUE(drawIsPortAbsent(7, 1.0));
}

TEST(DatasetDraws, TheShippedRandomisedDatasetDrawsQuickly) {
  const DatasetConfig c = loadDatasetConfig(kSource + "/configs/datasets/randomised.yaml");
  ASSERT_TRUE(c.random);
  EXPECT_GE(c.random->count, 1000);
  EXPECT_TRUE(c.held_out);
  const auto t0 = std::chrono::steady_clock::now();
  int absent = 0;
  for (int k = 0; k < 20; ++k) absent += c.sequence(k).scenario->bench.port.present ? 0 : 1;
  EXPECT_EQ(absent, 3);  // 20 × 0.15
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.0);
}

// The measured-noise set: every draw, the extra sensor draws too, about the measured DAVIS346.
TEST(DatasetDraws, TheShippedMeasuredNoiseDatasetDrawsAboutTheMeasuredSensor) {
  const DatasetConfig c = loadDatasetConfig(kSource + "/configs/datasets/measured_noise.yaml");
  ASSERT_TRUE(c.random);
  EXPECT_GE(c.random->sensor_draws, 2);
  const Scenario measured = loadScenario(kSource + "/configs/sensors/davis346.yaml");
  for (int k = 0; k < 6; ++k) {
    const DatasetSequence seq = c.sequence(k);
    std::vector<eventcam::DvsOptions> draws{seq.scenario->dvs};
    for (const SensorDraw& d : seq.more_sensor_draws) draws.push_back(d.dvs);
    ASSERT_EQ(static_cast<int>(draws.size()), c.random->totalSensorDraws());
    // The sensor_draws first ones at the measured noise; the quiet set's after them, at the
    // near-noiseless sensor's (randomised.yaml's ranges), with the other parameters as the first.
    for (auto q = draws.begin() + c.random->sensor_draws; q != draws.end(); ++q) {
      EXPECT_LE(q->shot_noise_rate_hz, 0.005) << k;
      EXPECT_LE(q->leak_rate_hz, 0.05) << k;
      q->shot_noise_rate_hz = measured.dvs.shot_noise_rate_hz, q->leak_rate_hz = measured.dvs.leak_rate_hz;
    }
    for (const eventcam::DvsOptions& d : draws) {
      for (const auto& [drawn, at] : {std::pair{d.shot_noise_rate_hz, measured.dvs.shot_noise_rate_hz},
                                      {d.leak_rate_hz, measured.dvs.leak_rate_hz},
                                      {d.refractory_s, measured.dvs.refractory_s},
                                      {d.jitter_s, measured.dvs.jitter_s},
                                      {d.reference_photocurrent_fa, measured.dvs.reference_photocurrent_fa}}) {
        EXPECT_GE(drawn, 0.1 * at * (1 - 1e-9)) << k;  // a decade either side
        EXPECT_LE(drawn, 10.0 * at * (1 + 1e-9)) << k;
      }
      EXPECT_GE(d.cutoff_hz, measured.dvs.cutoff_hz / 3.0 - 1e-9);
      EXPECT_LE(d.cutoff_hz, measured.dvs.cutoff_hz * 3.0 + 1e-9);
      EXPECT_NO_THROW(d.check());
    }
  }
}

}  // namespace
}  // namespace leo::sim
