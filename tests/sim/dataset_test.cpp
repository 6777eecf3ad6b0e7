// Training data from leosim's own chain: what a dataset holds, and that shards add up to one build.
#include "leo/sim/dataset.h"

#include <gtest/gtest.h>

#include "leo/core/error.h"
#include "leo/detect/training_set.h"
#include "temp_dir.h"

namespace leo::sim {
namespace {
namespace fs = std::filesystem;
using leo::testing::TempDir;

// Two 40 ms sequences of the fly-around at 1 sample per pixel: a few hundred events each.
fs::path writeConfig(TempDir& dir) {
  const std::string scenario = std::string(LEOSIM_SOURCE_DIR) + "/configs/scenarios/fly_around.yaml";
  const std::string run = "render_rate_hz: 100, time_sampling: fixed, samples_per_pixel: 1, max_depth: 1";
  return dir.write("dataset.yaml", "dataset:\n  events_per_window: 200\n  sequences:\n"
                                   "    - {name: early, scenario: " + scenario + ", start_s: 1.0, end_s: 1.04, " + run + "}\n"
                                   "    - {name: late, scenario: " + scenario + ", start_s: 3.0, end_s: 3.04, " + run + "}\n");
}

std::vector<std::string> filesUnder(const fs::path& root) {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root / "samples"))
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), root).string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Dataset, TwoShardsIntoOneFolderEqualOneBuild) {
  TempDir dir;
  const DatasetConfig config = loadDatasetConfig(writeConfig(dir));
  const fs::path whole = dir.path() / "whole", sharded = dir.path() / "sharded";
  const DatasetBuildResult one = buildDataset(config, whole, 2);
  EXPECT_EQ(one.sequences_built, 2);
  EXPECT_TRUE(one.missing.empty());
  ASSERT_GT(one.samples, 1);

  const DatasetBuildResult second = buildDataset(config, sharded, 2, {1, 2});
  EXPECT_EQ(second.sequences_built, 1);
  EXPECT_EQ(second.missing, std::vector<std::string>{"early"});
  const DatasetBuildResult first = buildDataset(config, sharded, 1, {0, 2});
  EXPECT_EQ(first.sequences_built, 1);
  EXPECT_TRUE(first.missing.empty());
  EXPECT_EQ(first.samples, one.samples);

  EXPECT_EQ(leo::testing::readFile(sharded / "samples.csv"), leo::testing::readFile(whole / "samples.csv"));
  ASSERT_EQ(filesUnder(sharded), filesUnder(whole));
  for (const auto& f : filesUnder(whole)) EXPECT_TRUE(leo::testing::readFile(sharded / f) == leo::testing::readFile(whole / f)) << f;

  // Every sample is a histogram with events and a ring label, from the sequence the index names.
  const auto samples = detect::readTrainingSet(whole);
  ASSERT_EQ(static_cast<int>(samples.size()), one.samples);
  for (const auto& s : samples) {
    double events = 0, label = 0;
    for (float v : s.histogram) events += static_cast<double>(v);
    for (auto v : s.label) label += v;
    EXPECT_NEAR(events, 200.0, 1e-3);
    EXPECT_GT(label, 50.0);
  }
  EXPECT_EQ(samples.front().sequence, "early");
  EXPECT_EQ(samples.back().sequence, "late");

  // Built again: nothing to do, same index.
  EXPECT_EQ(buildDataset(config, whole, 2).sequences_built, 0);
  EXPECT_THROW(parseShard("2/2"), InputError);
  EXPECT_THROW(parseShard("1-2"), InputError);
}

}  // namespace
}  // namespace leo::sim
