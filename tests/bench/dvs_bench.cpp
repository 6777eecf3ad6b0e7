// DVS emulator throughput on 346 × 260 frames with all noise on, in frames/s and events/s.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "leo/eventcam/dvs.h"
#include "leo/eventcam/io/frame_source.h"
#include "leo/eventcam/optics.h"
#include "leo/render/camera_model.h"
#include "leo/render/path_tracer.h"
#include "leo/sim/bench/bench_scene.h"
#include "leo/sim/config/scenario.h"
#include "leo/core/time.h"

namespace {

// Feeds pre-made frames frame_ns apart, cycling, and reports frames/s, events/s and events per frame.
void timeFrames(benchmark::State& state, leo::eventcam::DvsEmulator& dvs, const std::vector<std::vector<float>>& frames,
                std::int64_t frame_ns = 1'000'000) {
  std::int64_t t = 0;
  size_t f = 0;
  std::size_t events = 0;
  dvs.addFrame(frames[0], t);
  for (auto _ : state) {
    t += frame_ns;
    dvs.addFrame(frames[++f % frames.size()], t);
    events += dvs.takeEvents().size();
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["events_per_s"] = benchmark::Counter(static_cast<double>(events), benchmark::Counter::kIsRate);
  state.counters["events_per_frame"] = static_cast<double>(events) / static_cast<double>(state.iterations());
}

// Every noise source on, at rates that make each one show: hot pixels, shot noise, leak, reset
// noise and timing jitter.
leo::eventcam::DvsOptions allNoiseOn(const benchmark::State& state, leo::eventcam::DvsOptions o = {}) {
  o.threads = static_cast<int>(state.range(0));
  o.hot_pixel_fraction = 0.001;
  o.shot_noise_rate_hz = 1.0;
  o.leak_rate_hz = 0.1;
  o.reset_noise_sigma = 0.01;
  o.jitter_s = 1e-5;
  return o;
}

void BM_DvsFrames(benchmark::State& state) {
  leo::eventcam::DvsEmulator dvs(allNoiseOn(state));
  const size_t n = 346 * 260;
  // A moving sinusoidal pattern: every pixel changes, about a threshold per frame at the peaks.
  // Frames are made before timing so only the emulator is measured.
  std::vector<std::vector<float>> frames(64, std::vector<float>(n));
  for (int f = 0; f < 64; ++f)
    for (size_t i = 0; i < n; ++i)
      frames[static_cast<size_t>(f)][i] = static_cast<float>(200.0 * (1.2 + std::sin(0.05 * static_cast<double>(i % 346) + 0.3 * f)));
  timeFrames(state, dvs, frames);
}
BENCHMARK(BM_DvsFrames)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// A bench-like input: a bright ring sweeping across a dark frame, so a few per cent of the pixels
// change in any frame (what rendered docking sequences look like).
void BM_DvsMovingRing(benchmark::State& state) {
  leo::eventcam::DvsEmulator dvs(allNoiseOn(state));
  // 64 frames of a ring moving right by 0.5 px per frame (then back), made before timing.
  std::vector<std::vector<float>> frames(128, std::vector<float>(346 * 260));
  for (int f = 0; f < 128; ++f) {
    const double cx = 120.0 + 0.5 * (f < 64 ? f : 127 - f);
    for (int y = 0; y < 260; ++y)
      for (int x = 0; x < 346; ++x)
        frames[static_cast<size_t>(f)][static_cast<size_t>(y) * 346 + static_cast<size_t>(x)] =
            static_cast<float>(std::abs(std::hypot(x - cx, y - 130.0) - 40.0) < 3.0 ? 5000.0 : 20.0);
  }
  timeFrames(state, dvs, frames);
}
BENCHMARK(BM_DvsMovingRing)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// What `leosim run` feeds the sensor: every pixel changes every frame (path-tracing noise, here 5 %
// log-normal, fresh per frame, over a smooth background from 2 to 2000 lux) while a bright ring
// moves, so the fast path sees all pixels and the exact path the ring's edges and the noisiest ones.
void BM_DvsRenderedLike(benchmark::State& state) {
  leo::eventcam::DvsEmulator dvs(allNoiseOn(state));
  std::vector<std::vector<float>> frames(128, std::vector<float>(346 * 260));
  std::mt19937_64 noise(7);
  std::normal_distribution<double> unit;
  for (int f = 0; f < 128; ++f) {
    const double cx = 120.0 + 0.5 * (f < 64 ? f : 127 - f);
    for (int y = 0; y < 260; ++y)
      for (int x = 0; x < 346; ++x) {
        const double background = 2.0 * std::pow(1000.0, 0.5 + 0.5 * std::sin(0.03 * x) * std::cos(0.05 * y));
        const double lit = std::abs(std::hypot(x - cx, y - 130.0) - 40.0) < 3.0 ? 5000.0 : background;
        frames[static_cast<size_t>(f)][static_cast<size_t>(y) * 346 + static_cast<size_t>(x)] =
            static_cast<float>(lit * std::exp(0.05 * unit(noise)));
      }
  }
  timeFrames(state, dvs, frames);
}
BENCHMARK(BM_DvsRenderedLike)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The bench itself: 60 ms from the middle of the default scenario's run (the approach under way; its
// first frames barely move), rendered as `leosim run` renders them (its samples per pixel, seed and
// lens) at 400 Hz, the adaptive sampler's cap, and fed forwards then backwards so that the cycle has
// no jump. Rendering them takes about 10 s before the first timing.
struct RenderedBench {
  leo::sim::Scenario scenario = leo::sim::loadScenario(std::string(LEOSIM_SOURCE_DIR) + "/configs/scenarios/default.yaml");
  std::vector<std::vector<float>> frames;
  RenderedBench() {
    const leo::sim::Scenario& s = scenario;
    const leo::render::Scene scene(leo::sim::buildBenchScene(s.bench, s.lighting, s.look));
    const leo::render::CameraModel camera(s.bench.camera);
    leo::render::RenderOptions ro;
    ro.samples_per_pixel = s.run.samples_per_pixel;
    ro.max_depth = s.run.max_depth;
    ro.seed = s.seed;
    const std::vector<float> cosines = leo::eventcam::chiefRayCosines(camera.width(), camera.height(), camera.fx(),
                                                                      camera.principalPoint().x(), camera.principalPoint().y());
    const double end_s = s.run.end_s >= 0.0 ? s.run.end_s : s.endTime();
    for (int k = 0; k < kFrames; ++k) {
      const auto instant = scene.at(s.groupPosesAt(0.5 * (s.run.start_s + end_s) + k * kFrameS));
      std::vector<float> lux = leo::render::renderFrame(*instant, camera, s.bench.world_from_cam, ro).luminance;
      leo::eventcam::applyOptics(lux, cosines, s.optics);
      frames.push_back(std::move(lux));
    }
    for (int k = kFrames - 2; k > 0; --k) frames.push_back(frames[static_cast<size_t>(k)]);
  }
  static constexpr int kFrames = 24;
  static constexpr double kFrameS = 2.5e-3;
};

// Rendered once for every benchmark that uses it.
const RenderedBench& renderedBench() {
  static const RenderedBench bench;
  return bench;
}

void BM_DvsBenchFrames(benchmark::State& state) {
  const RenderedBench& bench = renderedBench();
  leo::eventcam::DvsEmulator dvs(allNoiseOn(state, bench.scenario.dvs));
  timeFrames(state, dvs, bench.frames, static_cast<std::int64_t>(RenderedBench::kFrameS * leo::kNsPerSecond));
}
BENCHMARK(BM_DvsBenchFrames)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// One of those frames held: a still input (a synthetic sequence's static stretch, a paused arm fed
// without fresh render noise), where only shot noise, hot pixels and the leak make events.
void BM_DvsStillFrame(benchmark::State& state) {
  const RenderedBench& bench = renderedBench();
  leo::eventcam::DvsEmulator dvs(allNoiseOn(state, bench.scenario.dvs));
  const std::vector<std::vector<float>> still(1, bench.frames[RenderedBench::kFrames / 2]);
  timeFrames(state, dvs, still, static_cast<std::int64_t>(RenderedBench::kFrameS * leo::kNsPerSecond));
}
BENCHMARK(BM_DvsStillFrame)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The frames `leosim events` is measured on: the default run's own, written by
//   leosim run configs/benchmarks/events_default_run.yaml --out DIR
// (307 EXR frames; tools/bench-events.sh makes them), named by LEOSIM_EVENTS_BENCH_FRAMES=DIR/frames. Decoded and passed through the lens before timing, fed
// forwards and backwards with the shipped DAVIS-346 noise.
void BM_DvsDefaultRunFrames(benchmark::State& state) {
  const char* dir = std::getenv("LEOSIM_EVENTS_BENCH_FRAMES");
  if (!dir) {
    state.SkipWithError("set LEOSIM_EVENTS_BENCH_FRAMES to a run's frames/ (tools/bench-events.sh)");
    return;
  }
  const leo::sim::Scenario s = leo::sim::loadScenario(std::string(LEOSIM_SOURCE_DIR) + "/configs/scenarios/default.yaml");
  const leo::render::CameraModel camera(s.bench.camera);
  const std::vector<float> cosines = leo::eventcam::chiefRayCosines(camera.width(), camera.height(), camera.fx(),
                                                                    camera.principalPoint().x(), camera.principalPoint().y());
  leo::eventcam::FrameSourceOptions so;
  so.width = camera.width(), so.height = camera.height();
  const auto source = leo::eventcam::openFrameSource(dir, so);
  std::vector<std::pair<std::int64_t, std::vector<float>>> frames;
  while (auto f = source->next()) {
    std::vector<float> lux = f->decode().luminance_cd_m2;
    leo::eventcam::applyOptics(lux, cosines, s.optics);
    frames.emplace_back(std::llround(f->t_s * leo::kNsPerSecond), std::move(lux));
  }
  leo::eventcam::DvsOptions o = s.dvs;
  o.threads = static_cast<int>(state.range(0));
  leo::eventcam::DvsEmulator dvs(o);
  // The run's frames forwards then backwards, over and over (the scene runs back through the same
  // poses, so there is no jump), each interval as long as the run's own: the emulator at work
  // rather than its first touch of memory.
  std::vector<std::int64_t> interval_ns;
  std::vector<size_t> order;
  for (size_t k = 1; k < frames.size(); ++k) order.push_back(k), interval_ns.push_back(frames[k].first - frames[k - 1].first);
  for (size_t k = frames.size() - 1; k-- > 0;) order.push_back(k), interval_ns.push_back(frames[k + 1].first - frames[k].first);
  std::int64_t t_ns = frames[0].first;
  std::size_t events = 0, fed = 0;
  dvs.addFrame(frames[0].second, t_ns);
  for (auto _ : state) {
    for (size_t k = 0; k < order.size(); ++k) {
      t_ns += interval_ns[k];
      dvs.addFrame(frames[order[k]].second, t_ns);
      events += dvs.takeEvents().size();
    }
    fed += order.size();
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(fed), benchmark::Counter::kIsRate);
  state.counters["events_per_frame"] = static_cast<double>(events) / static_cast<double>(fed);
}
BENCHMARK(BM_DvsDefaultRunFrames)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
