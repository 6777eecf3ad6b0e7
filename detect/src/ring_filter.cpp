#include "leo/detect/ring_filter.h"

#include <fmt/format.h>
#include <c10/util/hash.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <fstream>
#include <iterator>
#include <set>

#include "leo/core/atomic_file.h"
#include "leo/core/error.h"
#include "leo/core/rng.h"

namespace leo::detect {
namespace {

namespace nn = torch::nn;

std::string moduleName(const char* kind, int level, int conv) {
  // The v1-v3 models' names (conv1..conv3, up1..up3) stay what they were, so their files load.
  return conv == 0 ? fmt::format("{}{}", kind, level + 1) : fmt::format("{}{}_{}", kind, level + 1, conv + 1);
}

struct UNetImpl : nn::Module {
  UNetImpl(const RingFilterOptions& o) : skip(o.skip_connections) {
    int in = o.input_channels;
    for (int k = 0; k < o.levels; ++k) {
      const int c = o.channelsAt(k);
      encoder.emplace_back();
      for (int j = 0; j < (k == 0 ? 1 : o.convs_per_level); ++j)
        encoder.back().push_back(
            register_module(moduleName("conv", k, j), nn::Conv2d(nn::Conv2dOptions(j == 0 ? in : c, c, 3).padding(1))));
      in = c;
    }
    for (int j = 0; j < o.bottleneck_convs; ++j)
      bottleneck.push_back(register_module(moduleName("mid", 0, j), nn::Conv2d(nn::Conv2dOptions(in, in, 3).padding(1))));
    const int s = skip ? 2 : 1;  // skip connections double the decoder's inputs
    up.resize(static_cast<size_t>(o.levels), nullptr);
    for (int k = o.levels - 1; k >= 0; --k) {
      const int from = k == o.levels - 1 ? o.channelsAt(k) : o.channelsAt(k + 1) * s;
      up[static_cast<size_t>(k)] =
          register_module(moduleName("up", k, 0), nn::ConvTranspose2d(nn::ConvTranspose2dOptions(from, o.channelsAt(k), 2).stride(2)));
    }
    head = register_module("head", nn::Conv2d(nn::Conv2dOptions(o.channelsAt(0) * s, o.marker_head ? 2 : 1, 1)));
  }
  // Returns logits; the sigmoid is applied by the caller (and inside the loss, for stability).
  torch::Tensor forward(torch::Tensor x) {
    std::vector<torch::Tensor> skips;
    for (size_t k = 0; k < encoder.size(); ++k) {
      if (k > 0) x = torch::max_pool2d(x, 2);
      for (auto& conv : encoder[k]) x = torch::relu(conv(x));
      skips.push_back(x);
    }
    x = torch::max_pool2d(x, 2);
    for (auto& conv : bottleneck) x = torch::relu(conv(x));
    for (size_t k = encoder.size(); k-- > 0;) {
      x = torch::relu(up[k](x));
      if (skip) x = torch::cat({x, skips[k]}, 1);
    }
    return head(x);
  }
  // 2 × 2 max pooling of an even-sized map as two elementwise maxima of strided views: exact, and
  // in isolation 20× faster than max_pool2d on a full-resolution map, which also computes the argmax
  // indices only backward needs.
  static torch::Tensor pool2(const torch::Tensor& x) {
    const torch::Tensor rows = torch::maximum(x.slice(2, 0, x.size(2), 2), x.slice(2, 1, x.size(2), 2));
    return torch::maximum(rows.slice(3, 0, x.size(3), 2), rows.slice(3, 1, x.size(3), 2));
  }
  // forward()'s function for inference, about a fifth faster on a whole window here
  // (BM_DetectRingFilter against BM_DetectRingFilterAsTrained): every conv goes to oneDNN directly
  // (LibTorch's own choice sends small inputs, such as 1 × 48 × 18 × 22, and the transposed convs to
  // im2col and OpenBLAS), a 2 × 2 stride-2 transposed conv is a 1 × 1 conv to 4× its outputs and a
  // pixel shuffle, pooling skips the indices, and the head is folded into the last upsampling
  // (headOnQuads). The tests hold it to forward() within 1e-5.
  torch::Tensor infer(torch::Tensor x) {
    auto conv3 = [](const nn::Conv2d& c, const torch::Tensor& in) {
      torch::Tensor out = at::mkldnn_convolution(in, c->weight, c->bias, {1, 1}, {1, 1}, {1, 1}, 1);
      return out.relu_();
    };
    std::vector<torch::Tensor> skips;
    for (size_t k = 0; k < encoder.size(); ++k) {
      if (k > 0) x = pool2(x);
      for (auto& conv : encoder[k]) x = conv3(conv, x);
      skips.push_back(x);
    }
    x = pool2(x);
    for (auto& conv : bottleneck) x = conv3(conv, x);
    for (size_t k = encoder.size(); k-- > 0;) {
      const torch::Tensor& w = up[k]->weight;  // in × out × 2 × 2
      const torch::Tensor w1 = w.permute({1, 2, 3, 0}).reshape({w.size(1) * 4, w.size(0), 1, 1}).contiguous();
      const torch::Tensor b1 = up[k]->bias.repeat_interleave(4);
      torch::Tensor quads = at::mkldnn_convolution(x, w1, b1, {0, 0}, {1, 1}, {1, 1}, 1).relu_();  // out × 4 channels
      if (k == 0) return headOnQuads(quads, skip ? &skips[0] : nullptr);
      x = torch::pixel_shuffle(quads, 2);
      if (skip) x = torch::cat({x, skips[k]}, 1);
    }
    return at::mkldnn_convolution(x, head->weight, head->bias, {0, 0}, {1, 1}, {1, 1}, 1);
  }
  // The 1 × 1 head over [upsampled, skip] without building the full-resolution upsampled map or
  // the concatenation (8 % of a whole window, BM_DetectRingFilter 8.6-8.8 against 9.3-9.6 ms): the
  // head is linear, so its share on the upsampled channels is taken at half resolution on each of
  // the four sub-pixel channel groups (a block-diagonal 1 × 1 conv) and only its 1-2 output
  // channels are shuffled up, and its share on the skip channels added.
  torch::Tensor headOnQuads(const torch::Tensor& quads, const torch::Tensor* skip0) {
    const torch::Tensor& wh = head->weight;  // outputs × (up channels [+ skip channels]) × 1 × 1
    const int64_t outputs = wh.size(0), up_channels = quads.size(1) / 4;
    const torch::Tensor on_up = wh.slice(1, 0, up_channels).reshape({outputs, up_channels});
    // Output o at sub-pixel s reads channel c·4 + s of the quads with weight on_up[o][c].
    const torch::Tensor eye = torch::eye(4, wh.options());
    const torch::Tensor blocks =
        (on_up.reshape({outputs, 1, up_channels, 1}) * eye.reshape({1, 4, 1, 4})).reshape({outputs * 4, up_channels * 4, 1, 1});
    torch::Tensor out = torch::pixel_shuffle(
        at::mkldnn_convolution(quads, blocks.contiguous(), head->bias.repeat_interleave(4), {0, 0}, {1, 1}, {1, 1}, 1), 2);
    if (skip0) out += at::mkldnn_convolution(*skip0, wh.slice(1, up_channels).contiguous(), {}, {0, 0}, {1, 1}, {1, 1}, 1);
    return out;
  }
  bool skip;
  std::vector<std::vector<nn::Conv2d>> encoder;
  std::vector<nn::Conv2d> bottleneck;
  std::vector<nn::ConvTranspose2d> up;
  nn::Conv2d head{nullptr};
};
TORCH_MODULE(UNet);

int padTo(int n, int multiple) { return (n + multiple - 1) / multiple * multiple; }

// Where one sample's input is taken from: a width × height rectangle at (x0, y0), mirrored or not.
struct Crop {
  int x0 = 0, y0 = 0, width = 0, height = 0;
  bool flip_x = false, flip_y = false;
  // Index into the w-wide source image of the crop's row r, column q.
  size_t sourceIndex(int r, int q, int w) const {
    const int sr = y0 + (flip_y ? height - 1 - r : r), sq = x0 + (flip_x ? width - 1 - q : q);
    return static_cast<size_t>(sr) * static_cast<size_t>(w) + static_cast<size_t>(sq);
  }
};

// Histograms (normalised by their own peak, or by `peak`) → a zero-padded N × C × H' × W' network
// input of their crops.
torch::Tensor inputTensor(const std::vector<const std::vector<float>*>& histograms, const std::vector<Crop>& crops, int channels, int w,
                          int h, int multiple, float peak = -1.0f) {
  auto x = torch::zeros(
      {static_cast<long>(histograms.size()), channels, padTo(crops.front().height, multiple), padTo(crops.front().width, multiple)});
  auto xa = x.accessor<float, 4>();
  for (size_t b = 0; b < histograms.size(); ++b) {
    const std::vector<float> in = peak >= 0.0f ? normaliseHistogram(*histograms[b], peak) : normaliseHistogram(*histograms[b]);
    const Crop& k = crops[b];
    for (int c = 0; c < channels; ++c)
      for (int r = 0; r < k.height; ++r)
        for (int q = 0; q < k.width; ++q) xa[static_cast<long>(b)][c][r][q] = in[static_cast<size_t>(c) * h * w + k.sourceIndex(r, q, w)];
  }
  return x;
}

Crop wholeOf(const TrainingSample& s) { return Crop{0, 0, s.width, s.height, false, false}; }

// Samples → their input and the padded N × 1 × H' × W' 0/1 target, over each sample's crop.
std::pair<torch::Tensor, torch::Tensor> batchTensors(const std::vector<const TrainingSample*>& batch, const std::vector<Crop>& crops,
                                                     int channels, int multiple, bool markers = false) {
  const int w = batch.front()->width, h = batch.front()->height;
  std::vector<const std::vector<float>*> histograms;
  for (const TrainingSample* s : batch) histograms.push_back(&s->histogram);
  auto y = torch::zeros(
      {static_cast<long>(batch.size()), markers ? 2 : 1, padTo(crops.front().height, multiple), padTo(crops.front().width, multiple)});
  auto ya = y.accessor<float, 4>();
  for (size_t b = 0; b < batch.size(); ++b) {
    const Crop& k = crops[b];
    for (int r = 0; r < k.height; ++r)
      for (int q = 0; q < k.width; ++q) {
        const size_t i = k.sourceIndex(r, q, w);
        ya[static_cast<long>(b)][0][r][q] = batch[b]->label[i] ? 1.0f : 0.0f;
        if (markers) ya[static_cast<long>(b)][1][r][q] = batch[b]->marker_label[i] ? 1.0f : 0.0f;
      }
  }
  return {inputTensor(histograms, crops, channels, w, h, multiple), y};
}

// A training crop of one sample: square, side o.crop_px (the whole window when 0), on the ring
// (somewhere inside it) for a ring_crop_fraction of the samples that have one.
Crop drawCrop(const TrainingSample& s, const TrainingOptions& o, RandomSequence& rng) {
  Crop k = wholeOf(s);
  if (o.crop_px > 0) {
    k.width = k.height = o.crop_px;
    std::vector<int> ring;
    if (rng.uniform() < o.ring_crop_fraction)
      for (size_t i = 0; i < s.label.size(); ++i)
        if (s.label[i]) ring.push_back(static_cast<int>(i));
    if (!ring.empty()) {
      const int i = ring[rng.uniformInt(ring.size())];
      const int px = i % s.width, py = i / s.width;
      k.x0 = std::clamp(px - static_cast<int>(rng.uniformInt(static_cast<std::uint64_t>(o.crop_px))), 0, s.width - o.crop_px);
      k.y0 = std::clamp(py - static_cast<int>(rng.uniformInt(static_cast<std::uint64_t>(o.crop_px))), 0, s.height - o.crop_px);
    } else {
      k.x0 = static_cast<int>(rng.uniformInt(static_cast<std::uint64_t>(s.width - o.crop_px + 1)));
      k.y0 = static_cast<int>(rng.uniformInt(static_cast<std::uint64_t>(s.height - o.crop_px + 1)));
    }
  }
  if (o.flips) {
    k.flip_x = rng.uniform() < 0.5;
    k.flip_y = rng.uniform() < 0.5;
  }
  return k;
}

// The top-left width × height of a network output (sigmoid already applied), as a flat map.
std::vector<float> croppedProbability(const torch::Tensor& probability, int width, int height, int channel = 0) {
  const auto p = probability.contiguous();
  auto pa = p.accessor<float, 4>();
  std::vector<float> out(static_cast<size_t>(width) * height);
  for (int r = 0; r < height; ++r)
    for (int q = 0; q < width; ++q) out[static_cast<size_t>(r) * width + q] = pa[0][channel][r][q];
  return out;
}

torch::Tensor lossOf(const torch::Tensor& logits, const torch::Tensor& target, double dice_weight, double focal_gamma) {
  // Ring pixels are ~2 % of an image: weight them up in the BCE, and add the Dice term, which does
  // not care about the imbalance at all.
  const auto p = torch::sigmoid(logits);
  torch::Tensor bce;
  if (focal_gamma > 0.0) {
    // (1 - p_t)^γ: a pixel already called right adds almost nothing, so the loss is spent on what
    // is still called wrong.
    const auto per_pixel = torch::binary_cross_entropy_with_logits(logits, target, {}, torch::full({1}, 10.0), at::Reduction::None);
    const auto p_t = p * target + (1.0 - p) * (1.0 - target);
    bce = (torch::pow(1.0 - p_t, focal_gamma).detach() * per_pixel).mean();
  } else {
    bce = torch::binary_cross_entropy_with_logits(logits, target, {}, torch::full({1}, 10.0));
  }
  const auto dice = (2.0 * (p * target).sum() + 1.0) / (p.sum() + target.sum() + 1.0);
  return bce + dice_weight * (1.0 - dice);
}

// The ring's loss, plus the markers' (weighted) where the network has a marker head.
torch::Tensor totalLoss(const torch::Tensor& logits, const torch::Tensor& target, const TrainingOptions& o) {
  if (logits.size(1) == 1) return lossOf(logits, target, o.dice_weight, o.focal_gamma);
  return lossOf(logits.narrow(1, 0, 1), target.narrow(1, 0, 1), o.dice_weight, o.focal_gamma) +
         o.marker_weight * lossOf(logits.narrow(1, 1, 1), target.narrow(1, 1, 1), o.dice_weight, o.focal_gamma);
}

std::string num(double v) { return fmt::format("{}", v); }

}  // namespace

void RingFilterOptions::check() const {
  if (base_channels < 1 || base_channels > 256) throw OptionError("base_channels", "an integer in 1..256", std::to_string(base_channels));
  if (input_channels != 1 && input_channels != 2) throw OptionError("input_channels", "1 or 2", std::to_string(input_channels));
  if (levels < 1 || levels > 7) throw OptionError("levels", "an integer in 1..7", std::to_string(levels));
  if (convs_per_level < 1 || convs_per_level > 4)
    throw OptionError("convs_per_level", "an integer in 1..4", std::to_string(convs_per_level));
  if (bottleneck_convs < 0 || bottleneck_convs > 4)
    throw OptionError("bottleneck_convs", "an integer in 0..4", std::to_string(bottleneck_convs));
  if (max_channels < base_channels || max_channels > 1024)
    throw OptionError("max_channels", "an integer from base_channels (" + std::to_string(base_channels) + ") to 1024",
                      std::to_string(max_channels));
}

void checkTrainingCrop(const TrainingOptions& training, const RingFilterOptions& network, int width, int height) {
  const int multiple = 1 << network.levels;
  if (training.crop_px == 0) return;
  if (training.crop_px % multiple != 0)
    throw OptionError("crop_px", "a multiple of " + std::to_string(multiple) + " (2^levels)", std::to_string(training.crop_px));
  if (width > 0 && (training.crop_px > width || training.crop_px > height))
    throw OptionError("crop_px", "at most the windows' " + std::to_string(std::min(width, height)) + " px",
                      std::to_string(training.crop_px));
}

int RingFilterOptions::channelsAt(int level) const { return std::min(max_channels, base_channels << level); }

void TrainingOptions::check() const {
  if (epochs < 1) throw OptionError("epochs", "an integer >= 1", std::to_string(epochs));
  if (batch_size < 1) throw OptionError("batch_size", "an integer >= 1", std::to_string(batch_size));
  if (!(learning_rate > 0.0 && learning_rate < 1.0)) throw OptionError("learning_rate", "a number in (0, 1)", num(learning_rate));
  if (!(dice_weight >= 0.0)) throw OptionError("dice_weight", "a number >= 0", num(dice_weight));
  if (!(validation_fraction > 0.0 && validation_fraction < 1.0))
    throw OptionError("validation_fraction", "a number in (0, 1)", num(validation_fraction));
  if (threads < 0) throw OptionError("threads", "an integer >= 0", std::to_string(threads));
  if (crop_px < 0) throw OptionError("crop_px", "0 (whole windows) or a crop side in pixels", std::to_string(crop_px));
  if (!(ring_crop_fraction >= 0.0 && ring_crop_fraction <= 1.0))
    throw OptionError("ring_crop_fraction", "a number in [0, 1]", num(ring_crop_fraction));
  if (!(focal_gamma >= 0.0 && focal_gamma <= 10.0)) throw OptionError("focal_gamma", "a number in [0, 10]", num(focal_gamma));
  if (!(marker_weight >= 0.0 && marker_weight <= 100.0)) throw OptionError("marker_weight", "a number in [0, 100]", num(marker_weight));
}

struct RingFilter::Impl {
  RingFilterOptions options;
  UNet net{nullptr};
};

RingFilter::RingFilter(const RingFilterOptions& options, std::uint64_t seed) : impl_(std::make_unique<Impl>()) {
  options.check();
  impl_->options = options;
  torch::manual_seed(seed);
  impl_->net = UNet(options);
}
RingFilter::~RingFilter() = default;
RingFilter::RingFilter(RingFilter&&) noexcept = default;
RingFilter& RingFilter::operator=(RingFilter&&) noexcept = default;

const RingFilterOptions& RingFilter::options() const { return impl_->options; }

std::int64_t RingFilter::parameterCount() const {
  std::int64_t n = 0;
  for (const auto& p : impl_->net->parameters()) n += p.numel();
  return n;
}

void RingFilter::save(const std::filesystem::path& path) const {
  torch::serialize::OutputArchive archive;
  impl_->net->save(archive);
  archive.write("leosim_base_channels", torch::tensor(static_cast<std::int64_t>(impl_->options.base_channels)));
  archive.write("leosim_skip_connections", torch::tensor(static_cast<std::int64_t>(impl_->options.skip_connections)));
  archive.write("leosim_input_channels", torch::tensor(static_cast<std::int64_t>(impl_->options.input_channels)));
  archive.write("leosim_levels", torch::tensor(static_cast<std::int64_t>(impl_->options.levels)));
  archive.write("leosim_convs_per_level", torch::tensor(static_cast<std::int64_t>(impl_->options.convs_per_level)));
  archive.write("leosim_bottleneck_convs", torch::tensor(static_cast<std::int64_t>(impl_->options.bottleneck_convs)));
  archive.write("leosim_max_channels", torch::tensor(static_cast<std::int64_t>(impl_->options.max_channels)));
  archive.write("leosim_marker_head", torch::tensor(static_cast<std::int64_t>(impl_->options.marker_head)));
  // LibTorch writes the file itself, so the atomic write is done here with core's temporary name.
  const std::filesystem::path tmp = temporaryPathFor(path);
  if (!path.parent_path().empty()) std::filesystem::create_directories(path.parent_path());
  archive.save_to(tmp.string());
  std::filesystem::rename(tmp, path);
}

std::string modelFileSha1(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read the model file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return c10::sha1(bytes).str();
}

RingFilter RingFilter::load(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw InputError(path.string() + ": no such model file");
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path.string());
    torch::Tensor c, s, ic;
    archive.read("leosim_base_channels", c);
    archive.read("leosim_skip_connections", s);
    archive.read("leosim_input_channels", ic);
    RingFilterOptions o;
    o.base_channels = static_cast<int>(c.item<std::int64_t>());
    o.skip_connections = s.item<std::int64_t>() != 0;
    o.input_channels = static_cast<int>(ic.item<std::int64_t>());
    // Models from before the architecture was configurable lack these: they are the defaults.
    const auto optional = [&](const char* key, int& field) {
      torch::Tensor t;
      if (archive.try_read(key, t)) field = static_cast<int>(t.item<std::int64_t>());
    };
    optional("leosim_levels", o.levels);
    optional("leosim_convs_per_level", o.convs_per_level);
    optional("leosim_bottleneck_convs", o.bottleneck_convs);
    optional("leosim_max_channels", o.max_channels);
    int marker_head = 0;
    optional("leosim_marker_head", marker_head);
    o.marker_head = marker_head != 0;
    try {
      o.check();
    } catch (const OptionError& e) {
      throw InputError(path.string() + ": model's " + e.field() + " is " + e.got() + ", expected " + e.expected());
    }
    RingFilter f(o);
    f.impl_->net->load(archive);
    return f;
  } catch (const c10::Error&) {
    throw InputError(path.string() + ": not a leosim ring-filter model (truncated or corrupt)");
  }
}

std::vector<float> normaliseHistogram(const std::vector<float>& counts) {
  float peak = 0.0f;
  for (float v : counts) peak = std::max(peak, v);
  return normaliseHistogram(counts, peak);
}

std::vector<float> normaliseHistogram(const std::vector<float>& counts, float peak) {
  std::vector<float> out(counts.size());
  const float scale = peak > 0.0f ? 1.0f / std::log1p(peak) : 0.0f;
  for (size_t i = 0; i < counts.size(); ++i) out[i] = std::log1p(counts[i]) * scale;
  return out;
}

namespace {
float peakOf(const std::vector<float>& histogram) {
  return histogram.empty() ? 0.0f : *std::max_element(histogram.begin(), histogram.end());
}

// One whole window as the network's padded input, both graphs' (apply* and applyAsTrained).
torch::Tensor windowInput(const std::vector<float>& histogram, int width, int height, float peak, const RingFilterOptions& o) {
  return inputTensor({&histogram}, {Crop{0, 0, width, height, false, false}}, o.input_channels, width, height, 1 << o.levels, peak);
}
}  // namespace

std::vector<float> RingFilter::apply(const std::vector<float>& histogram, int width, int height) const {
  return applyWithPeak(histogram, width, height, peakOf(histogram));
}

std::vector<float> RingFilter::applyWithPeak(const std::vector<float>& histogram, int width, int height, float peak) const {
  return applyMapsWithPeak(histogram, width, height, peak).ring;
}

std::vector<float> RingFilter::applyAsTrained(const std::vector<float>& histogram, int width, int height) const {
  torch::NoGradGuard no_grad;
  impl_->net->eval();
  const torch::Tensor x = windowInput(histogram, width, height, peakOf(histogram), impl_->options);
  return croppedProbability(torch::sigmoid(impl_->net->forward(x)), width, height, 0);
}

RingFilter::Maps RingFilter::applyMapsWithPeak(const std::vector<float>& histogram, int width, int height, float peak) const {
  c10::InferenceMode inference;
  impl_->net->eval();
  const torch::Tensor p = torch::sigmoid(impl_->net->infer(windowInput(histogram, width, height, peak, impl_->options)));
  Maps maps{croppedProbability(p, width, height, 0), {}};
  if (impl_->options.marker_head) maps.markers = croppedProbability(p, width, height, 1);
  return maps;
}

double intersectionOverUnion(const std::vector<float>& probability, const std::vector<std::uint8_t>& label, float threshold) {
  std::size_t inter = 0, uni = 0;
  for (size_t i = 0; i < label.size(); ++i) {
    const bool a = probability[i] >= threshold, b = label[i] != 0;
    inter += a && b;
    uni += a || b;
  }
  return uni ? static_cast<double>(inter) / static_cast<double>(uni) : 1.0;
}

std::vector<EpochReport> RingFilter::train(const std::vector<TrainingSample>& samples, const TrainingOptions& o,
                                           const std::filesystem::path& checkpoint_dir,
                                           const std::function<void(const EpochReport&)>& on_epoch) {
  o.check();
  if (samples.size() < 2) throw InputError("training needs at least 2 samples, got " + std::to_string(samples.size()));
  for (const auto& s : samples)
    if (s.width != samples.front().width || s.height != samples.front().height ||
        s.histogram.size() != static_cast<size_t>(s.width) * s.height * impl_->options.input_channels ||
        s.label.size() != static_cast<size_t>(s.width) * s.height)
      throw InputError("training samples must all be " + std::to_string(samples.front().width) + " x " +
                       std::to_string(samples.front().height) + " with matching histogram and label sizes (sequence '" + s.sequence +
                       "' is not)");
  if (o.threads > 0) torch::set_num_threads(o.threads);
  checkTrainingCrop(o, impl_->options, samples.front().width, samples.front().height);
  if (impl_->options.marker_head)
    for (const auto& s : samples)
      if (s.marker_label.size() != s.label.size())
        throw InputError("a marker head needs the dataset's marker labels; sequence '" + s.sequence +
                         "' has none (a set made before they were written)");
  const int multiple = 1 << impl_->options.levels;

  // Split by sequence: consecutive windows of one sequence are nearly the same picture.
  std::set<std::string> names;
  for (const auto& s : samples) names.insert(s.sequence);
  std::vector<std::string> sequences(names.begin(), names.end());
  if (sequences.size() < 2) throw InputError("the train/validation split is by sequence: at least 2 sequences are needed");
  RandomSequence split_rng(o.seed, RngStream::kTraining, 0);
  for (size_t i = sequences.size(); i > 1; --i) std::swap(sequences[i - 1], sequences[split_rng.uniformInt(i)]);
  const size_t n_val = std::clamp<size_t>(static_cast<size_t>(std::lround(o.validation_fraction * static_cast<double>(sequences.size()))),
                                          1, sequences.size() - 1);
  const std::set<std::string> validation(sequences.begin(), sequences.begin() + static_cast<std::ptrdiff_t>(n_val));
  std::vector<const TrainingSample*> train_set, val_set;
  for (const auto& s : samples) (validation.count(s.sequence) ? val_set : train_set).push_back(&s);

  std::vector<EpochReport> reports;
  int first_epoch = 1;
  const auto model_ckpt = checkpoint_dir / "last_model.pt", optim_ckpt = checkpoint_dir / "last_optimizer.pt",
             epoch_ckpt = checkpoint_dir / "last_epoch.txt";
  const bool resume = !checkpoint_dir.empty() && std::filesystem::exists(epoch_ckpt) && std::filesystem::exists(model_ckpt) &&
                      std::filesystem::exists(optim_ckpt);
  if (resume) {
    *this = load(model_ckpt);
    std::ifstream in(epoch_ckpt);
    in >> first_epoch;
    ++first_epoch;
  }
  torch::optim::Adam adam(impl_->net->parameters(), torch::optim::AdamOptions(o.learning_rate));
  if (resume) torch::load(adam, optim_ckpt.string());
  for (int epoch = first_epoch; epoch <= o.epochs; ++epoch) {
    impl_->net->train();
    std::vector<const TrainingSample*> order = train_set;
    RandomSequence rng(o.seed, RngStream::kTraining, static_cast<std::uint64_t>(epoch));
    for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.uniformInt(i)]);
    RandomSequence crop_rng(o.seed, RngStream::kTraining, static_cast<std::uint64_t>(epoch), 1);
    double train_loss = 0.0;
    int batches = 0;
    for (size_t b = 0; b < order.size(); b += static_cast<size_t>(o.batch_size)) {
      const std::vector<const TrainingSample*> batch(
          order.begin() + static_cast<std::ptrdiff_t>(b),
          order.begin() + static_cast<std::ptrdiff_t>(std::min(order.size(), b + static_cast<size_t>(o.batch_size))));
      std::vector<Crop> crops;
      for (const TrainingSample* s : batch) crops.push_back(drawCrop(*s, o, crop_rng));
      const auto [x, y] = batchTensors(batch, crops, impl_->options.input_channels, multiple, impl_->options.marker_head);
      adam.zero_grad();
      const auto loss = totalLoss(impl_->net->forward(x), y, o);
      loss.backward();
      adam.step();
      train_loss += loss.item<double>();
      ++batches;
    }
    EpochReport report{epoch, train_loss / std::max(1, batches), 0.0, 0.0};
    {
      torch::NoGradGuard no_grad;
      impl_->net->eval();
      double iou = 0.0;
      for (const TrainingSample* s : val_set) {
        const auto [x, y] = batchTensors({s}, {wholeOf(*s)}, impl_->options.input_channels, multiple, impl_->options.marker_head);
        const auto logits = impl_->net->infer(x);  // what the pipeline will run
        report.validation_loss += totalLoss(logits, y, o).item<double>();
        iou += intersectionOverUnion(croppedProbability(torch::sigmoid(logits), s->width, s->height), s->label, 0.5f);
      }
      report.validation_loss /= static_cast<double>(val_set.size());
      report.validation_iou = iou / static_cast<double>(val_set.size());
    }
    reports.push_back(report);
    if (!checkpoint_dir.empty()) {
      std::filesystem::create_directories(checkpoint_dir);
      save(model_ckpt);
      torch::save(adam, optim_ckpt.string());
      std::ofstream(epoch_ckpt) << epoch << "\n";
    }
    if (on_epoch) on_epoch(report);
  }
  return reports;
}

}  // namespace leo::detect
