#pragma once
// The ring filter (seed paper, Algorithm 1, step 2): a U-Net-like CNN that maps an event histogram
// to the probability that each pixel lies on the docking ring. Conv + ReLU + max-pool stages down,
// transposed-conv + ReLU stages up (with skip connections), a sigmoid output of the input's size, no
// fully connected layer, so it only ever sees local structure and cannot learn where the port sits
// on one mock-up. The seed paper's (and the v1-v3 models') is three single-conv stages, a receptive
// field of about 20 px: less than the ring's diameter, so a glint's curved edge and the ring look
// alike to it. More levels and convs per level widen that field for a few more operations a pixel,
// since the added work is at low resolution. LibTorch stays behind this header (pimpl).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace leo::detect {

struct RingFilterOptions {
  int base_channels = 16;  // 16 → 32 → 64 down the encoder
  bool skip_connections = true;
  int input_channels = 1;    // 1: all events; 2: ON and OFF planes
  int levels = 3;            // pooling stages; level k runs at 1/2^k of the input's resolution
  int convs_per_level = 1;   // 3×3 convs at each encoder level but the first (full resolution: one)
  int bottleneck_convs = 0;  // 3×3 convs at the coarsest resolution, 1/2^levels
  int max_channels = 256;    // channels double down the encoder up to this
  // A second output: the probability that a pixel lies on one of the three markers (trained on the
  // dataset's marker labels). The markers pick the circle pose and give the roll; in the raw counts
  // of a cluttered window (a glint, gold foil) they hardly stand out.
  bool marker_head = false;
  void check() const;
  // Channels of encoder level k (0-based).
  int channelsAt(int level) const;
};

struct TrainingSample {
  int width = 0, height = 0;
  std::vector<float> histogram;            // input_channels × height × width event counts
  std::vector<std::uint8_t> label;         // height × width, 1 on the ring label (3 px thick)
  std::vector<std::uint8_t> marker_label;  // height × width, 1 on the markers; empty when not made
  std::string sequence;                    // train/validation split is by sequence, never within one
};

struct TrainingOptions {
  int epochs = 10;
  int batch_size = 8;
  double learning_rate = 1e-3;
  double dice_weight = 0.5;          // loss = BCE + dice_weight · (1 - Dice)
  double validation_fraction = 0.2;  // of sequences
  // 0: whole windows. Otherwise square crops of this side (a multiple of 2^levels), a fresh one per
  // sample each epoch; ring_crop_fraction of them hold part of the ring where the sample has one.
  int crop_px = 0;
  double ring_crop_fraction = 0.7;
  bool flips = false;  // random horizontal and vertical flips
  // Focal loss's γ: 0 is plain BCE; larger weights the pixels the network gets wrong (a glint's
  // bright edge called ring) over the many easy dark ones.
  double focal_gamma = 0.0;
  double marker_weight = 1.0;  // the marker head's loss beside the ring's (marker_head only)
  std::uint64_t seed = 1;
  int threads = 0;
  void check() const;
};

// Throws OptionError (field crop_px) unless the crop is a multiple of 2^levels and, where the
// windows' size is given, fits in them.
void checkTrainingCrop(const TrainingOptions& training, const RingFilterOptions& network, int width = 0, int height = 0);

struct EpochReport {
  int epoch = 0;
  double train_loss = 0.0, validation_loss = 0.0, validation_iou = 0.0;
};

// SHA-1 of a model file's bytes, hex: what a score computed with the model is keyed by.
std::string modelFileSha1(const std::filesystem::path& path);  // throws InputError

class RingFilter {
 public:
  explicit RingFilter(const RingFilterOptions& options = {}, std::uint64_t seed = 1);
  ~RingFilter();
  RingFilter(RingFilter&&) noexcept;
  RingFilter& operator=(RingFilter&&) noexcept;

  static RingFilter load(const std::filesystem::path& path);  // throws InputError
  void save(const std::filesystem::path& path) const;         // atomic

  const RingFilterOptions& options() const;
  std::int64_t parameterCount() const;
  // Probability map (height × width in [0, 1]) for one histogram; padded to a multiple of 2^levels inside.
  std::vector<float> apply(const std::vector<float>& histogram, int width, int height) const;
  // The same on a crop of a larger histogram, normalised by the whole histogram's peak (so a crop
  // sees the counts as the full frame would).
  std::vector<float> applyWithPeak(const std::vector<float>& histogram, int width, int height, float peak) const;
  // Both outputs of one pass: the ring's map, and the markers' (empty without a marker head).
  struct Maps {
    std::vector<float> ring, markers;
  };
  Maps applyMapsWithPeak(const std::vector<float>& histogram, int width, int height, float peak) const;
  // apply() through the graph training differentiates (max_pool2d, transposed convs, LibTorch's
  // choice of kernels) instead of the inference graph: slower, and the reference that inference
  // is held to.
  std::vector<float> applyAsTrained(const std::vector<float>& histogram, int width, int height) const;

  // Adam on BCE + Dice; checkpoints after every epoch into checkpoint_dir (when not empty) and
  // resumes from the last one there. on_epoch is called after each epoch (logging, progress).
  std::vector<EpochReport> train(const std::vector<TrainingSample>& samples, const TrainingOptions& options,
                                 const std::filesystem::path& checkpoint_dir, const std::function<void(const EpochReport&)>& on_epoch = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The network's input from raw counts: log(1 + n) scaled by its window maximum, so windows of
// 20 k and 35 k events look alike.
std::vector<float> normaliseHistogram(const std::vector<float>& counts);
std::vector<float> normaliseHistogram(const std::vector<float>& counts, float peak);
double intersectionOverUnion(const std::vector<float>& probability, const std::vector<std::uint8_t>& label, float threshold);

}  // namespace leo::detect
