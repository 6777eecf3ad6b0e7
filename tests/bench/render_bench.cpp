// Path-tracer throughput on the bench scene (every ray it casts: camera, bounce, shadow), and raw
// Embree rtcIntersect1 throughput on the same scene and camera rays, for the ratio.
#include <benchmark/benchmark.h>

#include <limits>
#include <memory>
#include <vector>

#include "leo/core/rng.h"
#include "leo/render/path_tracer.h"
#include "leo/sim/bench/bench_scene.h"
#include "leo/sim/config/scenario.h"

namespace {

struct Bench {
  leo::sim::Scenario s = leo::sim::loadScenario(std::string(LEOSIM_SOURCE_DIR) + "/configs/scenarios/default.yaml");
  leo::render::Scene scene{leo::sim::buildBenchScene(s.bench, s.lighting, s.look)};
  leo::render::CameraModel camera{s.bench.camera};
  std::unique_ptr<leo::render::SceneInstant> instant = scene.at(s.groupPosesAt(4.0));
};
Bench& bench() {
  static Bench b;
  return b;
}

void BM_PathTracerFrame(benchmark::State& state) {
  Bench& b = bench();
  leo::render::RenderOptions o;
  o.samples_per_pixel = 4;
  o.max_depth = 4;
  o.threads = static_cast<int>(state.range(0));
  std::uint64_t rays = 0;
  for (auto _ : state) rays += leo::render::renderFrame(*b.instant, b.camera, b.s.bench.world_from_cam, o).rays_traced;
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
  state.counters["camera_samples_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 346 * 260 * o.samples_per_pixel, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PathTracerFrame)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The default run's frames: 16 of them 5 ms apart from t = 4 s, at the shipped 4 spp (range(1) = 0)
// or a converged quality (1: Sobol', a shadow ray to every light at the first vertex, adaptive 4-32
// spp to 0.05; 2: configs/presets/quality/converged_events.yaml, the same adaptive sampling with the
// estimated light pick and the diffuse filter),
// rendered from scratch (range(0) = 0) or with the still samples kept (1). Both give
// the same frames; frames_per_s is what the run would see.
void BM_PathTracerMovingFrames(benchmark::State& state) {
  Bench& b = bench();
  leo::render::RenderOptions o;
  o.samples_per_pixel = 4;
  o.max_depth = 4;
  if (state.range(1) == 1) {
    o.sampler = leo::render::SamplerKind::kSobol;
    o.light_sampling = leo::render::LightSampling::kAllAtFirstVertex;
    o.adaptive.enabled = true;
    o.adaptive.min_samples_per_pixel = 4, o.adaptive.max_samples_per_pixel = 32, o.adaptive.target_log_error = 0.05;
  } else if (state.range(1) == 2) {
    // configs/presets/quality/converged_events.yaml
    o.sampler = leo::render::SamplerKind::kSobol;
    o.light_sampling = leo::render::LightSampling::kEstimated;
    o.diffuse_filter_radius_px = 8;
    o.diffuse_filter_path_share = 0.25;
    o.adaptive.enabled = true;
    o.adaptive.min_samples_per_pixel = 4, o.adaptive.max_samples_per_pixel = 32, o.adaptive.target_log_error = 0.05;
  }
  constexpr int kFrames = 16;
  std::vector<std::unique_ptr<leo::render::SceneInstant>> instants;
  for (int k = 0; k < kFrames; ++k) instants.push_back(b.scene.at(b.s.groupPosesAt(4.0 + 0.005 * k)));
  std::uint64_t rays = 0;
  for (auto _ : state) {
    leo::render::StaticSampleCache cache;
    for (const auto& instant : instants)
      rays += leo::render::renderFrame(*instant, b.camera, b.s.bench.world_from_cam, o, state.range(0) ? &cache : nullptr).rays_traced;
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations() * kFrames), benchmark::Counter::kIsRate);
  state.counters["rays_per_frame"] = static_cast<double>(rays) / static_cast<double>(state.iterations() * kFrames);
}
BENCHMARK(BM_PathTracerMovingFrames)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({0, 2})
    ->Args({1, 2})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RawEmbreeCameraRays(benchmark::State& state) {
  Bench& b = bench();
  leo::render::RayLog log;
  leo::RandomSequence rng(1, leo::RngStream::kTest);
  for (int y = 0; y < 260; ++y)
    for (int x = 0; x < 346; ++x) {
      log.origins.push_back(b.s.bench.world_from_cam.translation().cast<float>());
      log.directions.push_back(
          (b.s.bench.world_from_cam.linear() * b.camera.rayDirection({x + rng.uniform(-0.5, 0.5), y + rng.uniform(-0.5, 0.5)}))
              .cast<float>());
      log.t_max.push_back(std::numeric_limits<float>::infinity());
      log.time.push_back(0.0f);
      log.shadow.push_back(0);
    }
  for (auto _ : state) benchmark::DoNotOptimize(b.instant->rawTrace(log));
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * log.origins.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RawEmbreeCameraRays)->Unit(benchmark::kMillisecond);

// The ratio's denominator: exactly the rays one path-traced frame casts (camera, bounce and shadow,
// incoherent as they are), replayed through bare rtcIntersect1 / rtcOccluded1.
void BM_RawEmbreePathTracerRays(benchmark::State& state) {
  Bench& b = bench();
  static const leo::render::RayLog log = [&] {
    leo::render::RayLog l;
    leo::render::RenderOptions o;
    o.samples_per_pixel = 4;
    o.max_depth = 4;
    o.threads = 1;
    b.instant->recordRays(&l);
    leo::render::renderFrame(*b.instant, b.camera, b.s.bench.world_from_cam, o);
    b.instant->recordRays(nullptr);
    return l;
  }();
  for (auto _ : state) benchmark::DoNotOptimize(b.instant->rawTrace(log));
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * log.origins.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RawEmbreePathTracerRays)->Unit(benchmark::kMillisecond);

}  // namespace
