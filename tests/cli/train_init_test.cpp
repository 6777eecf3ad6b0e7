// `leosim train --init`: fine-tuning starts from the given model's weights and architecture. With a
// learning rate too small to move a weight, the fine-tuned model is the one it started from, while
// training afresh with the same flags is not.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "leo/detect/ring_filter.h"
#include "leo/detect/training_set.h"
#include "leosim_cli.h"
#include "temp_dir.h"

namespace {
namespace fs = std::filesystem;
using leo::testing::TempDir;

using Result = leo::testing::CliResult;
Result run(const std::string& args) { return leo::testing::runLeosim(args); }

constexpr int kSide = 32;

// Five sequences of two 32 × 32 windows, each a ring of events (radius 6 to 10 px) on speckle.
leo::detect::TrainingSample ringSample(int k) {
  leo::detect::TrainingSample s;
  s.width = s.height = kSide;
  s.histogram.assign(kSide * kSide, 0.0f);
  s.label.assign(kSide * kSide, 0);
  s.marker_label.assign(kSide * kSide, 0);
  const double r = 6.0 + 0.4 * k;
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) {
      const double d = std::hypot(x - 16.0, y - 16.0) - r;
      const auto i = static_cast<size_t>(y * kSide + x);
      if (std::abs(d) < 1.5) s.histogram[i] = 5.0f, s.label[i] = 1;
      if ((x * 7 + y * 13 + k) % 11 == 0) s.histogram[i] += 1.0f;
    }
  return s;
}

fs::path writeRingSet(const TempDir& dir) {
  const fs::path root = dir.path() / "rings";
  std::vector<leo::detect::TrainingSampleInfo> infos;
  for (int k = 0; k < 10; ++k) {
    const std::string sequence = "seq" + std::to_string(k / 2);
    const std::string file = leo::detect::trainingSampleFile(sequence, k % 2);
    leo::detect::writeTrainingSample(root, file, ringSample(k));
    infos.push_back({file, sequence, 0.1 * k, 0.1 * k + 0.1, {}});
  }
  leo::detect::writeTrainingIndex(root / "samples.csv", infos, kSide, kSide);
  return root;
}

double maxDifference(const fs::path& a, const fs::path& b) {
  const auto fa = leo::detect::RingFilter::load(a), fb = leo::detect::RingFilter::load(b);
  const auto h = ringSample(3).histogram;
  const auto pa = fa.apply(h, kSide, kSide), pb = fb.apply(h, kSide, kSide);
  double worst = 0.0;
  for (size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, static_cast<double>(std::abs(pa[i] - pb[i])));
  return worst;
}

TEST(TrainInit, FineTuningStartsFromTheModelsWeightsAndArchitecture) {
  TempDir dir;
  const fs::path set = writeRingSet(dir);
  const std::string d = dir.path().string();
  const std::string common = " --dataset " + set.string() + " --epochs 1 --threads 1";
  const Result base = run("train" + common + " --out " + d + "/base.pt --levels 2 --base-channels 2 --max-channels 4 --seed 3");
  ASSERT_EQ(base.rc, 0) << base.output;
  const Result tuned = run("train" + common + " --out " + d + "/tuned.pt --init " + d + "/base.pt --learning-rate 1e-30 --seed 4");
  ASSERT_EQ(tuned.rc, 0) << tuned.output;
  EXPECT_NE(tuned.output.find("parameters from " + d + "/base.pt"), std::string::npos) << tuned.output;
  const auto tuned_filter = leo::detect::RingFilter::load(d + "/tuned.pt");
  EXPECT_EQ(tuned_filter.options().levels, 2);  // the model's, not the flags' default of 3
  EXPECT_EQ(tuned_filter.options().base_channels, 2);
  EXPECT_LT(maxDifference(d + "/base.pt", d + "/tuned.pt"), 1e-6);
  const Result fresh =
      run("train" + common + " --out " + d + "/fresh.pt --levels 2 --base-channels 2 --max-channels 4 --learning-rate 1e-30 --seed 4");
  ASSERT_EQ(fresh.rc, 0) << fresh.output;
  EXPECT_GT(maxDifference(d + "/base.pt", d + "/fresh.pt"), 1e-3);
}

}  // namespace
