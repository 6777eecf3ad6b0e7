// The convergence study: its metrics on data with known answers, and a whole (tiny) study on the
// bench, where a quality equal to the reference must agree with it exactly and a cheaper one not.
#include "leo/sim/studies/convergence_study.h"

#include <gtest/gtest.h>

#include <cmath>

#include "leo/core/error.h"
#include "temp_dir.h"

namespace leo::sim {
namespace {
using leo::testing::TempDir;

eventcam::Event event(int x, int y, int polarity) {
  eventcam::Event e;
  e.x = static_cast<std::uint16_t>(x), e.y = static_cast<std::uint16_t>(y), e.polarity = static_cast<std::int8_t>(polarity);
  return e;
}

TEST(ConvergenceMetrics, CountsTilesAndShares) {
  const eventcam::EventStream ev{event(0, 0, 1), event(0, 0, -1), event(3, 3, 1), event(4, 0, 1), event(9, 5, -1)};
  const EventCountStats s = eventCountStats(ev, 10, 6);
  EXPECT_EQ(s.events, 5u);
  EXPECT_EQ(s.on, 3u);
  EXPECT_EQ(s.pixels_with_events, 4u);
  EXPECT_DOUBLE_EQ(s.onShare(), 0.6);
  const auto tiles = eventCountsPerTile(ev, 10, 6, 4);  // 3 × 2 tiles, the last column and row partial
  ASSERT_EQ(tiles.size(), 6u);
  EXPECT_EQ(tiles[0], 3.0);
  EXPECT_EQ(tiles[1], 1.0);
  EXPECT_EQ(tiles[5], 1.0);
}

TEST(ConvergenceMetrics, PearsonCorrelationOfKnownSeries) {
  EXPECT_NEAR(pearsonCorrelation({1, 2, 3, 4}, {2, 4, 6, 8}), 1.0, 1e-15);
  EXPECT_NEAR(pearsonCorrelation({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0, 1e-15);
  EXPECT_NEAR(pearsonCorrelation({1, 0, 1, 0}, {1, 1, 0, 0}), 0.0, 1e-15);
  EXPECT_EQ(pearsonCorrelation({1, 1, 1}, {1, 2, 3}), 0.0);
  EXPECT_THROW(pearsonCorrelation({1, 2}, {1}), std::invalid_argument);
}

TEST(ConvergenceMetrics, LogInputErrorSeparatesABiasFromFlicker) {
  const double dark = 0.05, d = 0.1;
  std::vector<std::vector<float>> ref, biased, flicker;
  for (int k = 0; k < 5; ++k) {
    ref.push_back(std::vector<float>(100, 10.0f));
    biased.push_back(std::vector<float>(100, static_cast<float>((10.0 + dark) * std::exp(d) - dark)));
    flicker.push_back(std::vector<float>(100, static_cast<float>((10.0 + dark) * std::exp(k % 2 ? d : -d) - dark)));
  }
  const LogInputError b = logInputError(biased, ref, dark, 0.1);
  EXPECT_NEAR(b.rms, d, 1e-6);
  EXPECT_NEAR(b.change_rms, 0.0, 1e-6);
  const LogInputError f = logInputError(flicker, ref, dark, 0.1);
  EXPECT_NEAR(f.rms, d, 1e-6);
  EXPECT_NEAR(f.change_rms, 2.0 * d, 1e-6);
  EXPECT_EQ(f.change_over_limit, 1.0);
  EXPECT_EQ(b.change_over_limit, 0.0);
}

TEST(ConvergenceStudy, AQualityEqualToTheReferenceAgreesExactlyAndACheaperOneDoesNot) {
  TempDir dir;
  const auto file = dir.write("s.yaml", "extends: [" + std::string(LEOSIM_SOURCE_DIR) + "/configs/scenarios/default.yaml, " +
                                            std::string(LEOSIM_SOURCE_DIR) + "/configs/presets/quality/legacy_4spp.yaml]\n" +
                                            "run: {samples_per_pixel: 1, max_depth: 2}\nsensor: {aps: {enabled: false}}\n");
  const Scenario s = loadScenario(file);
  ConvergenceStudyOptions o = defaultConvergenceStudy(s, {2}, 4);
  o.start_s = 0.5, o.end_s = 0.51, o.rate_hz = 300.0;  // 4 frames
  o.reference.run.max_depth = 2;
  RenderQuality same{"same_as_reference", o.reference.run};
  o.qualities.push_back(same);
  const auto rows = runConvergenceStudy(s, o, dir.path() / "out");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_TRUE(rows[0].is_reference);
  EXPECT_GT(rows[0].events.events, 100u);
  const ConvergenceRow& copy = rows[3];
  EXPECT_EQ(copy.events.events, rows[0].events.events);
  EXPECT_DOUBLE_EQ(copy.count_correlation, 1.0);
  EXPECT_EQ(copy.log_error.rms, 0.0);
  // The regions split the events, and the mock-up (at 0.5 s, about 0.9 m away) has events of its own.
  for (const auto& r : rows) {
    std::size_t sum = 0;
    for (const auto& g : r.regions) sum += g.events;
    EXPECT_EQ(sum, r.events.events) << r.name;
  }
  EXPECT_GT(rows[0].regions[static_cast<size_t>(ImageRegion::kMockup)].events, 0u);
  EXPECT_DOUBLE_EQ(copy.regions[static_cast<size_t>(ImageRegion::kPort)].count_correlation, 1.0);
  const ConvergenceRow& one_spp = rows[1];  // the scenario's own quality
  EXPECT_EQ(one_spp.mean_spp, 1.0);
  EXPECT_LT(one_spp.count_correlation, 1.0);
  EXPECT_GT(one_spp.log_error.change_rms, 0.0);
  EXPECT_GT(one_spp.render_s, 0.0);
  for (const char* f : {"convergence.csv", "convergence.md", "plots/convergence.png", "manifest.json",
                        "events/reference_spp4_all_lights.h5", "events/scenario.h5"})
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / f)) << f;
  const std::string csv = leo::testing::readFile(dir.path() / "out/convergence.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);

  // Again: every frame comes from the cache, with the render time it took when it was made.
  const auto again = runConvergenceStudy(s, o, dir.path() / "out");
  EXPECT_EQ(again[1].render_s, one_spp.render_s);
  EXPECT_EQ(again[1].events.events, one_spp.events.events);
}

TEST(ConvergenceStudy, QualitiesRenderOnTheirOwnTimeSamplingWhenAsked) {
  TempDir dir;
  const auto file = dir.write("s.yaml", "extends: [" + std::string(LEOSIM_SOURCE_DIR) + "/configs/scenarios/default.yaml, " +
                                            std::string(LEOSIM_SOURCE_DIR) + "/configs/presets/quality/legacy_4spp.yaml]\n" +
                                            "run: {samples_per_pixel: 1, max_depth: 1}\nsensor: {aps: {enabled: false}}\n");
  const Scenario s = loadScenario(file);
  ConvergenceStudyOptions o = defaultConvergenceStudy(s, {}, 1);
  o.start_s = 0.5, o.end_s = 0.51, o.rate_hz = 300.0;  // the reference: 4 frames
  o.reference.run.max_depth = 1;
  o.own_time_sampling = true;
  o.qualities.clear();
  RenderQuality same{"same", o.reference.run};
  same.run.sampling.adaptive = false, same.run.sampling.rate_hz = 300.0;
  RenderQuality half{"half_rate", same.run};
  half.run.sampling.rate_hz = 150.0;  // 0.5 and 0.50667 s
  RenderQuality paced{"paced", same.run};
  paced.run.sampling.adaptive = true;
  paced.run.sampling.min_rate_hz = paced.run.sampling.max_rate_hz = 200.0;  // 0.5, 0.505, 0.51 s
  o.qualities = {same, half, paced};
  const auto rows = runConvergenceStudy(s, o, dir.path() / "out");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].frames, 4u);
  // On the reference's own times a quality equal to it agrees exactly, where and when.
  EXPECT_EQ(rows[1].frames, 4u);
  EXPECT_TRUE(rows[1].log_error_measured);
  EXPECT_EQ(rows[1].events.events, rows[0].events.events);
  EXPECT_DOUBLE_EQ(rows[1].count_correlation_4x4_10ms, 1.0);
  EXPECT_EQ(rows[2].frames, 2u);
  EXPECT_EQ(rows[3].frames, 3u);
  for (size_t k : {2u, 3u}) {
    EXPECT_FALSE(rows[k].log_error_measured) << rows[k].name;
    EXPECT_GT(rows[k].events.events, 0u) << rows[k].name;
  }
  const std::string md = leo::testing::readFile(dir.path() / "out/convergence.md");
  EXPECT_NE(md.find("when its own time sampling said"), std::string::npos);
  EXPECT_NE(md.find("| – | – | –"), std::string::npos);
  // Again from the cache: the paced frames keep the pace they were rendered at.
  const auto again = runConvergenceStudy(s, o, dir.path() / "out");
  EXPECT_EQ(again[3].frames, 3u);
  EXPECT_EQ(again[3].render_s, rows[3].render_s);
  EXPECT_EQ(again[3].events.events, rows[3].events.events);
}

TEST(ConvergenceMetrics, CountsPerTileAndTimeBin) {
  eventcam::EventStream ev{event(0, 0, 1), event(5, 0, 1), event(0, 0, -1), event(0, 0, 1)};
  ev[0].t_ns = 1000, ev[1].t_ns = 9'999, ev[2].t_ns = 10'000, ev[3].t_ns = 30'000;  // the last past 3 bins of 10 µs from 0
  const auto c = eventCountsPerTileAndBin(ev, 8, 4, 4, 0, 10'000, 3);               // 2 × 1 tiles
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(c, (std::vector<double>{1, 1, 1, 0, 0, 0}));
}

TEST(ConvergenceStudy, ShippedQualitiesFilesLoad) {
  const Scenario s = loadScenario(std::string(LEOSIM_SOURCE_DIR) + "/configs/scenarios/default.yaml");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(LEOSIM_SOURCE_DIR) + "/configs/studies")) {
    if (entry.path().filename().string().rfind("convergence_", 0) != 0) continue;
    ConvergenceStudyOptions o = defaultConvergenceStudy(s, {}, 256);
    EXPECT_NO_THROW(readQualitiesFile(entry.path(), s, o)) << entry.path();
    EXPECT_NO_THROW(o.check()) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 2);
  ConvergenceStudyOptions rates = defaultConvergenceStudy(s, {}, 256);
  readQualitiesFile(std::string(LEOSIM_SOURCE_DIR) + "/configs/studies/convergence_rates.yaml", s, rates);
  ASSERT_EQ(rates.qualities.size(), 6u);
  EXPECT_DOUBLE_EQ(rates.qualities[3].run.sampling.rate_hz, 40.0);
  EXPECT_TRUE(rates.qualities[5].run.sampling.adaptive);
}

TEST(ConvergenceStudy, BadWindowsAndQualityFilesSayWhatIsWrong) {
  TempDir dir;
  const Scenario s = loadScenario(std::string(LEOSIM_SOURCE_DIR) + "/configs/scenarios/default.yaml");
  ConvergenceStudyOptions o = defaultConvergenceStudy(s, {2}, 4);
  o.start_s = 0.5, o.end_s = 0.5;
  try {
    o.check();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected start < end"), std::string::npos) << e.what();
  }
  const auto bad = dir.write("q.yaml", "qualities:\n  fast: {samples_per_pixel: 0}\n");
  try {
    readQualitiesFile(bad, s, o);
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("q.yaml:2"), std::string::npos) << m;
    EXPECT_NE(m.find("samples_per_pixel"), std::string::npos) << m;
  }
  const auto typo = dir.write("t.yaml", "qualities:\n  fast: {samples_per_pixl: 2}\n");
  EXPECT_THROW(readQualitiesFile(typo, s, o), InputError);
  const auto folder = dir.write("f.yaml", "qualities:\n  ../up: {samples_per_pixel: 2}\n");
  try {
    readQualitiesFile(folder, s, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("they name folders), got '../up'"), std::string::npos) << e.what();
  }
  const auto ref = dir.write("r.yaml", "reference: {name: hq, samples_per_pixel: 64}\nqualities:\n  fast: {samples_per_pixel: 2}\n");
  readQualitiesFile(ref, s, o);
  EXPECT_EQ(o.reference.name, "hq");
  EXPECT_EQ(o.reference.run.samples_per_pixel, 64);
  ASSERT_EQ(o.qualities.size(), 1u);
}

}  // namespace
}  // namespace leo::sim

namespace leo::sim {
namespace {

// What docs/render-quality.md says of the shipped quality: the fly-around's window, two render seeds sensed by
// one DVS at the scenario's own 40 frames a second, agree per pixel at 0.95 or better (at the
// 4-spp defaults shipped before, 0.46). The study as a user runs it, with the shipped qualities file.
TEST(ConvergenceStudy, TwoRenderSeedsOfTheShippedFlyAroundGiveTheSameEvents) {
  TempDir dir;
  const std::string src = LEOSIM_SOURCE_DIR;
  const Scenario s = loadScenario(src + "/configs/scenarios/fly_around.yaml");
  ConvergenceStudyOptions o;
  readQualitiesFile(src + "/configs/studies/convergence_render_seeds.yaml", s, o);
  o.rate_hz = 40.0;
  o.own_time_sampling = true;
  const std::vector<ConvergenceRow> rows = runConvergenceStudy(s, o, dir.path());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_TRUE(rows[0].is_reference);
  EXPECT_GT(rows[1].events.events, 50000u);
  EXPECT_GE(rows[1].count_correlation, 0.95);
  EXPECT_GE(rows[1].count_correlation_4x4, 0.99);
}

}  // namespace
}  // namespace leo::sim
