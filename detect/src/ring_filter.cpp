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

struct UNetImpl : nn::Module {
  UNetImpl(const RingFilterOptions& o) : skip(o.skip_connections) {
    const int c = o.base_channels;
    conv1 = register_module("conv1", nn::Conv2d(nn::Conv2dOptions(o.input_channels, c, 3).padding(1)));
    conv2 = register_module("conv2", nn::Conv2d(nn::Conv2dOptions(c, 2 * c, 3).padding(1)));
    conv3 = register_module("conv3", nn::Conv2d(nn::Conv2dOptions(2 * c, 4 * c, 3).padding(1)));
    const int s = skip ? 2 : 1;  // skip connections double the decoder's inputs
    up3 = register_module("up3", nn::ConvTranspose2d(nn::ConvTranspose2dOptions(4 * c, 4 * c, 2).stride(2)));
    up2 = register_module("up2", nn::ConvTranspose2d(nn::ConvTranspose2dOptions(4 * c * s, 2 * c, 2).stride(2)));
    up1 = register_module("up1", nn::ConvTranspose2d(nn::ConvTranspose2dOptions(2 * c * s, c, 2).stride(2)));
    head = register_module("head", nn::Conv2d(nn::Conv2dOptions(c * s, 1, 1)));
  }
  // Returns logits; the sigmoid is applied by the caller (and inside the loss, for stability).
  torch::Tensor forward(const torch::Tensor& x) {
    const auto e1 = torch::relu(conv1(x));
    const auto e2 = torch::relu(conv2(torch::max_pool2d(e1, 2)));
    const auto e3 = torch::relu(conv3(torch::max_pool2d(e2, 2)));
    auto d = torch::relu(up3(torch::max_pool2d(e3, 2)));
    if (skip) d = torch::cat({d, e3}, 1);
    d = torch::relu(up2(d));
    if (skip) d = torch::cat({d, e2}, 1);
    d = torch::relu(up1(d));
    if (skip) d = torch::cat({d, e1}, 1);
    return head(d);
  }
  bool skip;
  nn::Conv2d conv1{nullptr}, conv2{nullptr}, conv3{nullptr}, head{nullptr};
  nn::ConvTranspose2d up3{nullptr}, up2{nullptr}, up1{nullptr};
};
TORCH_MODULE(UNet);

int padTo8(int n) { return (n + 7) / 8 * 8; }

// Histograms → a zero-padded N × C × H' × W' network input.
torch::Tensor inputTensor(const std::vector<const std::vector<float>*>& histograms, int channels, int w, int h, float peak = -1.0f) {
  auto x = torch::zeros({static_cast<long>(histograms.size()), channels, padTo8(h), padTo8(w)});
  auto xa = x.accessor<float, 4>();
  for (size_t b = 0; b < histograms.size(); ++b) {
    const std::vector<float> in = peak >= 0.0f ? normaliseHistogram(*histograms[b], peak) : normaliseHistogram(*histograms[b]);
    for (int c = 0; c < channels; ++c)
      for (int r = 0; r < h; ++r)
        for (int q = 0; q < w; ++q) xa[static_cast<long>(b)][c][r][q] = in[(static_cast<size_t>(c) * h + r) * w + q];
  }
  return x;
}

// Samples → their input and the padded N × 1 × H' × W' 0/1 target.
std::pair<torch::Tensor, torch::Tensor> batchTensors(const std::vector<const TrainingSample*>& batch, int channels) {
  const int w = batch.front()->width, h = batch.front()->height;
  std::vector<const std::vector<float>*> histograms;
  for (const TrainingSample* s : batch) histograms.push_back(&s->histogram);
  auto y = torch::zeros({static_cast<long>(batch.size()), 1, padTo8(h), padTo8(w)});
  auto ya = y.accessor<float, 4>();
  for (size_t b = 0; b < batch.size(); ++b)
    for (int r = 0; r < h; ++r)
      for (int q = 0; q < w; ++q) ya[static_cast<long>(b)][0][r][q] = batch[b]->label[static_cast<size_t>(r) * w + q] ? 1.0f : 0.0f;
  return {inputTensor(histograms, channels, w, h), y};
}

// The top-left width × height of a network output (sigmoid already applied), as a flat map.
std::vector<float> croppedProbability(const torch::Tensor& probability, int width, int height) {
  const auto p = probability.contiguous();
  auto pa = p.accessor<float, 4>();
  std::vector<float> out(static_cast<size_t>(width) * height);
  for (int r = 0; r < height; ++r)
    for (int q = 0; q < width; ++q) out[static_cast<size_t>(r) * width + q] = pa[0][0][r][q];
  return out;
}

torch::Tensor lossOf(const torch::Tensor& logits, const torch::Tensor& target, double dice_weight) {
  // Ring pixels are ~2 % of an image: weight them up in the BCE, and add the Dice term, which does
  // not care about the imbalance at all.
  const auto bce = torch::binary_cross_entropy_with_logits(logits, target, {}, torch::full({1}, 10.0));
  const auto p = torch::sigmoid(logits);
  const auto dice = (2.0 * (p * target).sum() + 1.0) / (p.sum() + target.sum() + 1.0);
  return bce + dice_weight * (1.0 - dice);
}

std::string num(double v) { return fmt::format("{}", v); }

}  // namespace

void RingFilterOptions::check() const {
  if (base_channels < 1 || base_channels > 256) throw OptionError("base_channels", "an integer in 1..256", std::to_string(base_channels));
  if (input_channels != 1 && input_channels != 2) throw OptionError("input_channels", "1 or 2", std::to_string(input_channels));
}

void TrainingOptions::check() const {
  if (epochs < 1) throw OptionError("epochs", "an integer >= 1", std::to_string(epochs));
  if (batch_size < 1) throw OptionError("batch_size", "an integer >= 1", std::to_string(batch_size));
  if (!(learning_rate > 0.0 && learning_rate < 1.0)) throw OptionError("learning_rate", "a number in (0, 1)", num(learning_rate));
  if (!(dice_weight >= 0.0)) throw OptionError("dice_weight", "a number >= 0", num(dice_weight));
  if (!(validation_fraction > 0.0 && validation_fraction < 1.0)) throw OptionError("validation_fraction", "a number in (0, 1)", num(validation_fraction));
  if (threads < 0) throw OptionError("threads", "an integer >= 0", std::to_string(threads));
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

std::vector<float> RingFilter::apply(const std::vector<float>& histogram, int width, int height) const {
  return applyWithPeak(histogram, width, height, histogram.empty() ? 0.0f : *std::max_element(histogram.begin(), histogram.end()));
}

std::vector<float> RingFilter::applyWithPeak(const std::vector<float>& histogram, int width, int height, float peak) const {
  torch::NoGradGuard no_grad;
  impl_->net->eval();
  const torch::Tensor x = inputTensor({&histogram}, impl_->options.input_channels, width, height, peak);
  return croppedProbability(torch::sigmoid(impl_->net->forward(x)), width, height);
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
                                           const std::filesystem::path& checkpoint_dir, const std::function<void(const EpochReport&)>& on_epoch) {
  o.check();
  if (samples.size() < 2) throw InputError("training needs at least 2 samples, got " + std::to_string(samples.size()));
  for (const auto& s : samples)
    if (s.width != samples.front().width || s.height != samples.front().height ||
        s.histogram.size() != static_cast<size_t>(s.width) * s.height * impl_->options.input_channels || s.label.size() != static_cast<size_t>(s.width) * s.height)
      throw InputError("training samples must all be " + std::to_string(samples.front().width) + " x " + std::to_string(samples.front().height) +
                       " with matching histogram and label sizes (sequence '" + s.sequence + "' is not)");
  if (o.threads > 0) torch::set_num_threads(o.threads);

  // Split by sequence: consecutive windows of one sequence are nearly the same picture.
  std::set<std::string> names;
  for (const auto& s : samples) names.insert(s.sequence);
  std::vector<std::string> sequences(names.begin(), names.end());
  if (sequences.size() < 2) throw InputError("the train/validation split is by sequence: at least 2 sequences are needed");
  RandomSequence split_rng(o.seed, RngStream::kTraining, 0);
  for (size_t i = sequences.size(); i > 1; --i) std::swap(sequences[i - 1], sequences[split_rng.uniformInt(i)]);
  const size_t n_val = std::clamp<size_t>(static_cast<size_t>(std::lround(o.validation_fraction * static_cast<double>(sequences.size()))), 1, sequences.size() - 1);
  const std::set<std::string> validation(sequences.begin(), sequences.begin() + static_cast<std::ptrdiff_t>(n_val));
  std::vector<const TrainingSample*> train_set, val_set;
  for (const auto& s : samples) (validation.count(s.sequence) ? val_set : train_set).push_back(&s);

  std::vector<EpochReport> reports;
  int first_epoch = 1;
  const auto model_ckpt = checkpoint_dir / "last_model.pt", optim_ckpt = checkpoint_dir / "last_optimizer.pt", epoch_ckpt = checkpoint_dir / "last_epoch.txt";
  const bool resume = !checkpoint_dir.empty() && std::filesystem::exists(epoch_ckpt) && std::filesystem::exists(model_ckpt) && std::filesystem::exists(optim_ckpt);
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
    double train_loss = 0.0;
    int batches = 0;
    for (size_t b = 0; b < order.size(); b += static_cast<size_t>(o.batch_size)) {
      const std::vector<const TrainingSample*> batch(order.begin() + static_cast<std::ptrdiff_t>(b),
                                                     order.begin() + static_cast<std::ptrdiff_t>(std::min(order.size(), b + static_cast<size_t>(o.batch_size))));
      const auto [x, y] = batchTensors(batch, impl_->options.input_channels);
      adam.zero_grad();
      const auto loss = lossOf(impl_->net->forward(x), y, o.dice_weight);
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
        const auto [x, y] = batchTensors({s}, impl_->options.input_channels);
        const auto logits = impl_->net->forward(x);
        report.validation_loss += lossOf(logits, y, o.dice_weight).item<double>();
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
