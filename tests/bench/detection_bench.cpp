// Per-window latency of each detection stage and of the whole pipeline (the committed model, one
// 20,000-event window of a ring among clutter on the 346 × 260 sensor).
#include <benchmark/benchmark.h>

#include <cmath>

#include "leo/core/rng.h"
#include "leo/detect/pipeline.h"
#include "leo/render/camera_model.h"

namespace {
using namespace leo;

constexpr int kW = 346, kH = 260;

// 60 % of the events on a ring of radius 25 px (both edges of a 3 px band), the rest on two
// crease-like lines and uniform speckle, in time order.
eventcam::EventStream ringWindow(int count) {
  RandomSequence rng(3, RngStream::kTest);
  eventcam::EventStream ev(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    double x, y;
    const double u = rng.uniform();
    if (u < 0.6) {
      const double a = rng.uniform(0.0, 2 * M_PI), r = 25.0 + rng.uniform(-1.5, 1.5);
      x = 173 + r * std::cos(a), y = 130 + 0.95 * r * std::sin(a);
    } else if (u < 0.8) {
      const double s = rng.uniform(0.0, 1.0);
      x = 40 + 260 * s, y = 40 + 150 * s;
    } else {
      x = rng.uniform(0, kW - 1), y = rng.uniform(0, kH - 1);
    }
    ev[static_cast<size_t>(i)] = {i * 1000, static_cast<std::uint16_t>(std::clamp(x, 0.0, kW - 1.0)),
                                  static_cast<std::uint16_t>(std::clamp(y, 0.0, kH - 1.0)),
                                  static_cast<std::int8_t>(rng.uniform() < 0.5 ? 1 : -1), eventcam::EventLabel::kSignal};
  }
  return ev;
}

struct Fixture {
  eventcam::EventStream events = ringWindow(20000);
  detect::EventWindow window{0, 20000, 0, 20000 * 1000};
  detect::RingFilter filter = detect::RingFilter::load(std::string(LEOSIM_SOURCE_DIR) + "/assets/models/ring_filter.pt");
  render::CameraModel camera{render::davis346WithLens("4.5mm")};
  detect::DetectionOptions options;
  std::vector<float> histogram = detect::eventHistogram(events, window, kW, kH);
  std::vector<float> probability = filter.apply(histogram, kW, kH);
};
Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_DetectHistogram(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(detect::eventHistogram(f.events, f.window, kW, kH));
}
BENCHMARK(BM_DetectHistogram)->Unit(benchmark::kMillisecond);

void BM_DetectRingFilter(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(f.filter.apply(f.histogram, kW, kH));
}
BENCHMARK(BM_DetectRingFilter)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same window through the training graph (RingFilter::applyAsTrained): what the inference
// graph saves.
void BM_DetectRingFilterAsTrained(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(f.filter.applyAsTrained(f.histogram, kW, kH));
}
BENCHMARK(BM_DetectRingFilterAsTrained)->Unit(benchmark::kMillisecond)->UseRealTime();

// What a ring-filter architecture costs a whole window, whatever its weights (random here): what to
// look at before training one. Arguments: levels, convs per level, bottleneck convs, base channels,
// channel cap.
void BM_DetectRingFilterArchitecture(benchmark::State& state) {
  auto& f = fixture();
  detect::RingFilterOptions o;
  o.levels = static_cast<int>(state.range(0));
  o.convs_per_level = static_cast<int>(state.range(1));
  o.bottleneck_convs = static_cast<int>(state.range(2));
  o.base_channels = static_cast<int>(state.range(3));
  o.max_channels = static_cast<int>(state.range(4));
  const detect::RingFilter filter(o, 1);
  for (auto _ : state) benchmark::DoNotOptimize(filter.apply(f.histogram, kW, kH));
  state.counters["parameters"] = static_cast<double>(filter.parameterCount());
}
BENCHMARK(BM_DetectRingFilterArchitecture)
    ->Args({3, 1, 0, 8, 256})
    ->Args({5, 2, 2, 8, 64})
    ->Args({5, 2, 2, 4, 32})
    ->Args({5, 2, 2, 4, 64})
    ->Args({5, 2, 2, 6, 96})
    ->Args({6, 2, 2, 4, 64})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_DetectSkeleton(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(detect::skeletonPoints(f.probability, kW, kH, f.options.skeleton));
}
BENCHMARK(BM_DetectSkeleton)->Unit(benchmark::kMillisecond);

void BM_DetectRansac(benchmark::State& state) {
  // A skeleton-like input: 160 points on the ring with 0.5 px noise and 120 clutter points.
  RandomSequence rng(4, RngStream::kTest);
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 160; ++i) {
    const double a = 2 * M_PI * i / 160.0;
    pts.emplace_back(173 + 25 * std::cos(a) + rng.normal(0, 0.5), 130 + 24 * std::sin(a) + rng.normal(0, 0.5));
  }
  for (int i = 0; i < 120; ++i) pts.emplace_back(rng.uniform(0, kW), rng.uniform(0, kH));
  auto& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(detect::ransacEllipse(pts, f.options.ransac));
}
BENCHMARK(BM_DetectRansac)->Unit(benchmark::kMillisecond);

void BM_DetectWholePipeline(benchmark::State& state) {
  auto& f = fixture();
  const detect::DetectionPipeline pipeline(f.filter, f.camera, f.options);
  int found = 0;
  for (auto _ : state) found += pipeline.detect(f.events, f.window, nullptr).found;
  state.counters["windows_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["found_fraction"] = static_cast<double>(found) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_DetectWholePipeline)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
