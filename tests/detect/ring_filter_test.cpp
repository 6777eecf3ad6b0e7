#include "leo/detect/ring_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "leo/core/error.h"
#include "synthetic_histograms.h"
#include "temp_dir.h"

namespace leo::detect {
namespace {
using leo::testing::TempDir;
using testing::syntheticSample;
using testing::syntheticSampleWithMarkers;
using testing::syntheticSet;

// Mean IoU over 20 whole 64 × 48 windows no training set drew.
double heldOutIou(const RingFilter& f) {
  double iou = 0.0;
  const int held_out = 20;
  for (int i = 0; i < held_out; ++i) {
    const TrainingSample s = syntheticSample(999, static_cast<std::uint64_t>(i), 64, 48, "new");
    iou += intersectionOverUnion(f.apply(s.histogram, s.width, s.height), s.label, 0.5f);
  }
  return iou / held_out;
}

TEST(RingFilter, ArchitectureIsFullyConvolutionalAndCounted) {
  const RingFilter f(RingFilterOptions{16, true, 1});
  // conv 1→16, 16→32, 32→64 (3×3), deconv 64→64, 128→32, 64→16 (2×2), head 32→1 (1×1), with biases.
  EXPECT_EQ(f.parameterCount(), (9 * 16 + 16) + (9 * 16 * 32 + 32) + (9 * 32 * 64 + 64) + (4 * 64 * 64 + 64) + (4 * 128 * 32 + 32) +
                                    (4 * 64 * 16 + 16) + (32 + 1));
  // Any size works: padded to a multiple of 2^levels inside, cropped back.
  const std::vector<float> out = f.apply(std::vector<float>(37 * 29, 1.0f), 37, 29);
  EXPECT_EQ(out.size(), 37u * 29u);
  for (float p : out) EXPECT_TRUE(p >= 0.0f && p <= 1.0f);
}

TEST(RingFilter, TheInferenceGraphComputesWhatTrainingDifferentiates) {
  // Shapes that pad (37 × 29), every level count the options allow a 64 px window, with and without
  // skips and a marker head: the oneDNN pooling/upsampling rewrite must be the same function.
  const TrainingSample s = syntheticSample(7, 3, 64, 48, "x");
  std::vector<float> odd(37 * 29);
  for (size_t i = 0; i < odd.size(); ++i) odd[i] = static_cast<float>((i * 7919) % 13);
  for (const int levels : {1, 3, 5})
    for (const bool skip : {true, false})
      for (const bool markers : {false, true}) {
        RingFilterOptions o{6, skip, 1};
        o.levels = levels, o.convs_per_level = 2, o.bottleneck_convs = levels == 5 ? 2 : 0, o.max_channels = 48, o.marker_head = markers;
        const RingFilter f(o, 3);
        for (const auto& [histogram, w, h] : {std::tuple{s.histogram, s.width, s.height}, std::tuple{odd, 37, 29}}) {
          const std::vector<float> fast = f.apply(histogram, w, h), reference = f.applyAsTrained(histogram, w, h);
          ASSERT_EQ(fast.size(), reference.size());
          float worst = 0.0f;
          for (size_t i = 0; i < fast.size(); ++i) worst = std::max(worst, std::abs(fast[i] - reference[i]));
          const auto [lo, hi] = std::minmax_element(reference.begin(), reference.end());
          const float spread = *hi - *lo;
          EXPECT_LT(worst, 1e-5f) << "levels " << levels << " skip " << skip << " markers " << markers << " " << w << "x" << h;
          EXPECT_GT(spread, 1e-3f) << "a map that does not vary tests nothing";
        }
      }
}

TEST(RingFilter, DeeperNetworksAreCountedPaddedAndRoundTrip) {
  RingFilterOptions o{4, true, 1};
  o.levels = 4, o.convs_per_level = 2, o.bottleneck_convs = 1, o.max_channels = 16;
  const RingFilter f(o, 2);
  const auto conv = [](int in, int out) { return 9 * in * out + out; };
  const auto up = [](int in, int out) { return 4 * in * out + out; };
  // Channels 4, 8, 16, 16 (capped); one conv at full resolution, two below; one at 1/16.
  EXPECT_EQ(f.parameterCount(), conv(1, 4) + conv(4, 8) + conv(8, 8) + conv(8, 16) + conv(16, 16) + conv(16, 16) + conv(16, 16) +
                                    conv(16, 16) + up(16, 16) + up(32, 16) + up(32, 8) + up(16, 4) + (8 + 1));
  // 37 × 29 is padded to 48 × 32 (multiples of 2^4) inside and cropped back.
  const TrainingSample s = syntheticSample(4, 0, 37, 29, "x");
  const std::vector<float> out = f.apply(s.histogram, 37, 29);
  ASSERT_EQ(out.size(), 37u * 29u);
  TempDir dir;
  f.save(dir.path() / "deep.pt");
  const RingFilter g = RingFilter::load(dir.path() / "deep.pt");
  EXPECT_EQ(g.options().levels, 4);
  EXPECT_EQ(g.options().convs_per_level, 2);
  EXPECT_EQ(g.options().bottleneck_convs, 1);
  EXPECT_EQ(g.options().max_channels, 16);
  EXPECT_EQ(g.apply(s.histogram, 37, 29), out);
}

TEST(RingFilter, ModelFilesFromBeforeTheDepthOptionsLoadAsThreeLevels) {
  const RingFilter f = RingFilter::load(std::string(LEOSIM_SOURCE_DIR) + "/assets/models/ring_filter_v3.pt");
  EXPECT_EQ(f.options().levels, 3);
  EXPECT_EQ(f.options().convs_per_level, 1);
  EXPECT_EQ(f.options().bottleneck_convs, 0);
  EXPECT_EQ(f.parameterCount(), 15177);
}

TEST(RingFilter, CroppedFlippedFocalTrainingFindsWholeHeldOutRings) {
  // Trained on 32 px crops only, judged on whole 64 × 48 windows: what a fully convolutional
  // network learns on crops carries to the full frame.
  RingFilter f(RingFilterOptions{8, true, 1}, 3);
  TrainingOptions o;
  o.epochs = 10;
  o.learning_rate = 3e-3;
  o.seed = 3;
  o.crop_px = 32;
  o.flips = true;
  o.focal_gamma = 2.0;
  const auto reports = f.train(syntheticSet(1, 20, 10), o, {});
  EXPECT_LT(reports.back().validation_loss, 0.7 * reports.front().validation_loss);
  EXPECT_GT(heldOutIou(f), 0.6) << "mean IoU on held-out whole windows";
}

TEST(RingFilter, AMarkerHeadLearnsTheMarkersBesideTheRing) {
  RingFilterOptions net{8, true, 1};
  net.marker_head = true;
  RingFilter f(net, 3);
  // One more output channel on the 1 × 1 head: 16 weights and a bias.
  EXPECT_EQ(f.parameterCount(), RingFilter(RingFilterOptions{8, true, 1}, 3).parameterCount() + 17);
  const std::vector<TrainingSample> set = syntheticSet(1, 20, 10, true);
  TrainingOptions o;
  o.epochs = 25;
  o.learning_rate = 3e-3;
  o.seed = 3;
  f.train(set, o, {});
  double ring = 0.0, markers = 0.0;
  const int held_out = 20;
  for (int i = 0; i < held_out; ++i) {
    const TrainingSample s = syntheticSampleWithMarkers(999, static_cast<std::uint64_t>(i), 64, 48, "new");
    const RingFilter::Maps maps = f.applyMapsWithPeak(s.histogram, 64, 48, *std::max_element(s.histogram.begin(), s.histogram.end()));
    ASSERT_EQ(maps.markers.size(), s.marker_label.size());
    ring += intersectionOverUnion(maps.ring, s.label, 0.5f);
    markers += intersectionOverUnion(maps.markers, s.marker_label, 0.5f);
  }
  EXPECT_GT(ring / held_out, 0.5) << "ring IoU on held-out samples";
  EXPECT_GT(markers / held_out, 0.3) << "marker IoU on held-out samples";
  TempDir dir;
  f.save(dir.path() / "m.pt");
  EXPECT_TRUE(RingFilter::load(dir.path() / "m.pt").options().marker_head);
  // A set without marker labels cannot train it.
  RingFilter g(net, 3);
  try {
    g.train(syntheticSet(1, 4, 2), o, {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "a marker head needs the dataset's marker labels; sequence 'seq0' has none (a set made before they were written)");
  }
}

TEST(RingFilter, TrainingReducesValidationLossAndFindsHeldOutRings) {
  RingFilter f(RingFilterOptions{8, true, 1}, 3);
  TrainingOptions o;
  o.epochs = 8;
  o.batch_size = 8;
  o.learning_rate = 3e-3;
  o.seed = 3;
  const auto reports = f.train(syntheticSet(1, 20, 10), o, {});
  ASSERT_EQ(reports.size(), 8u);
  EXPECT_LT(reports.back().validation_loss, 0.7 * reports.front().validation_loss);
  EXPECT_GT(heldOutIou(f), 0.5) << "mean IoU on held-out samples";
}

TEST(RingFilter, SaveLoadGivesIdenticalOutputsAndTrainingResumes) {
  TempDir dir;
  RingFilter f(RingFilterOptions{4, true, 1}, 5);
  TrainingOptions o;
  o.epochs = 2;
  o.seed = 5;
  const auto set = syntheticSet(2, 4, 4);
  f.train(set, o, dir.path() / "ckpt");
  f.save(dir.path() / "model.pt");
  const RingFilter g = RingFilter::load(dir.path() / "model.pt");
  const TrainingSample s = syntheticSample(7, 0, 64, 48, "x");
  EXPECT_EQ(f.apply(s.histogram, 64, 48), g.apply(s.histogram, 64, 48));
  // Resuming from the checkpoint runs only the epochs that are left.
  RingFilter h(RingFilterOptions{4, true, 1}, 5);
  o.epochs = 3;
  const auto resumed = h.train(set, o, dir.path() / "ckpt");
  ASSERT_EQ(resumed.size(), 1u);
  EXPECT_EQ(resumed.front().epoch, 3);
}

TEST(RingFilter, BadModelFilesAndOptionsFailClearly) {
  TempDir dir;
  EXPECT_THROW(RingFilter::load(dir.path() / "none.pt"), InputError);
  const auto junk = dir.write("junk.pt", "not a model");
  try {
    RingFilter::load(junk);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), junk.string() + ": not a leosim ring-filter model (truncated or corrupt)");
  }
  EXPECT_THROW(RingFilter(RingFilterOptions{0, true, 1}), OptionError);
  TrainingOptions o;
  o.epochs = 0;
  EXPECT_THROW(o.check(), OptionError);
  RingFilterOptions deep{8, true, 1};
  deep.levels = 0;
  EXPECT_THROW(deep.check(), OptionError);
  deep.levels = 4, deep.max_channels = 4;
  EXPECT_THROW(deep.check(), OptionError);
  deep.max_channels = 64;
  TrainingOptions crop;
  crop.crop_px = 40;
  try {
    checkTrainingCrop(crop, deep);
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "crop_px");
    EXPECT_EQ(e.expected(), "a multiple of 16 (2^levels)");
  }
  crop.crop_px = 64;
  EXPECT_NO_THROW(checkTrainingCrop(crop, deep, 64, 64));
  EXPECT_THROW(checkTrainingCrop(crop, deep, 64, 48), OptionError);
}

}  // namespace
}  // namespace leo::detect
