// Training data from leosim's own chain: what a dataset holds, and that shards add up to one build.
#include "leo/sim/datasets/dataset.h"

#include <gtest/gtest.h>

#include "leo/core/error.h"
#include "leo/detect/training_set.h"
#include "leo/sim/truth/ring_truth.h"
#include "temp_dir.h"
#include "tiny_dataset.h"

namespace leo::sim {
namespace {
namespace fs = std::filesystem;
using leo::testing::TempDir;

std::vector<std::string> filesUnder(const fs::path& root) {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root / "samples"))
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), root).string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Dataset, TwoShardsIntoOneFolderEqualOneBuild) {
  TempDir dir;
  const DatasetConfig config = loadDatasetConfig(leo::testing::writeTinyDatasetConfig(dir));
  const fs::path whole = dir.path() / "whole", sharded = dir.path() / "sharded";
  const DatasetBuildResult one = buildDataset(config, whole, 2);
  EXPECT_EQ(one.sequences_built, 3);
  EXPECT_TRUE(one.missing.empty());
  ASSERT_GT(one.samples, 1);

  const DatasetBuildResult second = buildDataset(config, sharded, 2, {1, 2});
  EXPECT_EQ(second.sequences_built, 1);
  EXPECT_EQ(second.missing, (std::vector<std::string>{"early", "portless"}));
  const DatasetBuildResult first = buildDataset(config, sharded, 1, {0, 2});
  EXPECT_EQ(first.sequences_built, 2);
  EXPECT_TRUE(first.missing.empty());
  EXPECT_EQ(first.samples, one.samples);

  EXPECT_EQ(leo::testing::readFile(sharded / "samples.csv"), leo::testing::readFile(whole / "samples.csv"));
  ASSERT_EQ(filesUnder(sharded), filesUnder(whole));
  for (const auto& f : filesUnder(whole)) EXPECT_TRUE(leo::testing::readFile(sharded / f) == leo::testing::readFile(whole / f)) << f;

  // Every sample is a histogram with events, a ring label and a marker label, from the sequence the
  // index names, with the truth at its mid time; the port-less sequence has empty labels.
  const auto samples = detect::readTrainingSet(whole);
  int width = 0, height = 0;
  const auto infos = detect::readTrainingIndex(whole / "samples.csv", &width, &height);
  ASSERT_EQ(static_cast<int>(samples.size()), one.samples);
  ASSERT_EQ(infos.size(), samples.size());
  const render::CameraModel camera(config.sequences[0].scenario->bench.camera);
  for (size_t k = 0; k < samples.size(); ++k) {
    const auto& s = samples[k];
    double events = 0, label = 0, markers = 0;
    for (float v : s.histogram) events += static_cast<double>(v);
    for (auto v : s.label) label += v;
    for (auto v : s.marker_label) markers += v;
    EXPECT_NEAR(events, 200.0, 1e-3);
    ASSERT_EQ(s.marker_label.size(), s.label.size());
    const detect::SampleTruth& g = infos[k].truth;
    const Scenario& scenario = *config.sequences[s.sequence == "early" ? 0 : s.sequence == "late" ? 1 : 2].scenario;
    const RingTruth truth =
        computeRingTruth(camera, scenario.camFromRingAt(0.5 * (infos[k].t_start_s + infos[k].t_end_s)), scenario.bench.port);
    if (s.sequence == "portless") {
      EXPECT_EQ(label, 0.0);
      EXPECT_EQ(markers, 0.0);
      EXPECT_FALSE(g.visible);
      EXPECT_FALSE(g.ellipse_valid);
      continue;
    }
    EXPECT_GT(label, 50.0);
    EXPECT_GT(markers, 10.0);
    EXPECT_TRUE(g.visible);
    ASSERT_TRUE(g.ellipse_valid);
    EXPECT_NEAR(g.q.norm(), 1.0, 1e-12);
    // Written at the mid time (9 decimals of the window's ends), so within a microsecond's motion.
    EXPECT_LT((g.ellipse.centre_px - truth.ellipse.centre_px).norm(), 1e-3);
    EXPECT_NEAR(g.ellipse.semi_major_px, truth.ellipse.semi_major_px, 1e-3);
  }
  EXPECT_EQ(samples.front().sequence, "early");
  EXPECT_EQ(samples.back().sequence, "portless");
  EXPECT_EQ(config.sequences[2].scenario->look.augmentation.panel, "printed_checker");
  const std::string manifest = leo::testing::readFile(whole / "sequences/portless/manifest.json");
  EXPECT_NE(manifest.find("dataset: augmentation printed_checker (around_port), port absent"), std::string::npos);

  // Built again: nothing to do, same index.
  EXPECT_EQ(buildDataset(config, whole, 2).sequences_built, 0);
  EXPECT_THROW(parseShard("2/2"), InputError);
  EXPECT_THROW(parseShard("1-2"), InputError);
}

TEST(Dataset, IndexRoundTripsTheTruthAndReadsOlderIndexes) {
  TempDir dir;
  detect::TrainingSampleInfo a{"samples/s/000000.npy", "s", 0.1, 0.2, {}};
  a.truth.visible = true;
  a.truth.t_m = {0.01, -0.02, 0.6};
  a.truth.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  a.truth.ellipse_valid = true;
  a.truth.ellipse.centre_px = {170.25, 131.5};
  a.truth.ellipse.semi_major_px = 25.125, a.truth.ellipse.semi_minor_px = 23.0, a.truth.ellipse.angle_rad = 0.7;
  detect::TrainingSampleInfo b{"samples/s/000001.npy", "s", 0.2, 0.3, {}};  // not visible, no ellipse
  const auto csv = dir.path() / "samples.csv";
  detect::writeTrainingIndex(csv, {a, b}, 346, 260);
  int w = 0, h = 0;
  const auto back = detect::readTrainingIndex(csv, &w, &h);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].truth.t_m, a.truth.t_m);
  EXPECT_EQ(back[0].truth.q.coeffs(), a.truth.q.coeffs());
  EXPECT_EQ(back[0].truth.ellipse.centre_px, a.truth.ellipse.centre_px);
  EXPECT_NEAR(back[0].truth.ellipse.angle_rad, 0.7, 1e-15);
  EXPECT_FALSE(back[1].truth.visible);
  EXPECT_FALSE(back[1].truth.ellipse_valid);
  // Sets made before the truth columns still read (without truth).
  const auto legacy =
      dir.write("legacy.csv", "sample,file,sequence,width,height,t_start_s,t_end_s\n0,samples/s/000000.npy,s,346,260,0.1,0.2\n");
  EXPECT_EQ(detect::readTrainingIndex(legacy, &w, &h).size(), 1u);
  std::string text = leo::testing::readFile(csv);
  text.replace(text.find(",1,0.01,"), 8, ",1,x.01,");
  const auto bad = dir.write("bad.csv", text);
  try {
    detect::readTrainingIndex(bad, &w, &h);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), bad.string() + ":2: column 9: expected a number, got 'x.01'");
  }
}

// A small set on disk: `sequences` of two 4 × 3 samples each, histogram values tagging the sequence.
fs::path writeSmallSet(const TempDir& dir, const std::string& name, const std::vector<std::string>& sequences) {
  const fs::path root = dir.path() / name;
  std::vector<detect::TrainingSampleInfo> infos;
  for (size_t k = 0; k < sequences.size(); ++k)
    for (int i = 0; i < 2; ++i) {
      detect::TrainingSample s;
      s.width = 4, s.height = 3;
      s.histogram.assign(12, static_cast<float>(10 * k + static_cast<size_t>(i)));
      s.label.assign(12, 0);
      s.marker_label.assign(12, 0);
      const std::string file = detect::trainingSampleFile(sequences[k], i);
      detect::writeTrainingSample(root, file, s);
      infos.push_back({file, sequences[k], 0.1 * i, 0.1 * i + 0.1, {}});
    }
  detect::writeTrainingIndex(root / "samples.csv", infos, 4, 3);
  return root;
}

TEST(Dataset, SeveralSetsTrainAsOneUnlessTheyShareASequence) {
  TempDir dir;
  const fs::path listed = writeSmallSet(dir, "listed", {"approach", "drift"});
  const fs::path drawn = writeSmallSet(dir, "drawn", {"random_00000"});
  const auto both = detect::readTrainingSets({listed, drawn});
  ASSERT_EQ(both.size(), 6u);
  EXPECT_EQ(both[0].sequence, "approach");
  EXPECT_EQ(both[3].sequence, "drift");
  EXPECT_EQ(both[3].histogram[0], 11.0f);
  EXPECT_EQ(both[4].sequence, "random_00000");
  EXPECT_EQ(both[5].histogram[0], 1.0f);
  // The same folder twice, or two builds of one config, would put a sequence on both sides of the split.
  try {
    detect::readTrainingSets({listed, drawn, listed});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), listed.string() + ": sequence 'approach' is also in " + listed.string() +
                                         "; training splits by sequence name, so each may come from one dataset only");
  }
}

}  // namespace
}  // namespace leo::sim
