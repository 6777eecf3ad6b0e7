// Path-tracer throughput on the bench scene (every ray it casts: camera, bounce, shadow), and raw
// Embree rtcIntersect1 throughput on the same scene and camera rays, for the ratio.
#include <benchmark/benchmark.h>

#include <limits>

#include "leo/core/rng.h"
#include "leo/render/path_tracer.h"
#include "leo/sim/bench_scene.h"
#include "leo/sim/scenario.h"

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

void BM_RawEmbreeCameraRays(benchmark::State& state) {
  Bench& b = bench();
  leo::render::RayLog log;
  leo::RandomSequence rng(1, leo::RngStream::kTest);
  for (int y = 0; y < 260; ++y)
    for (int x = 0; x < 346; ++x) {
      log.origins.push_back(b.s.bench.world_from_cam.translation().cast<float>());
      log.directions.push_back((b.s.bench.world_from_cam.linear() * b.camera.rayDirection({x + rng.uniform(-0.5, 0.5), y + rng.uniform(-0.5, 0.5)})).cast<float>());
      log.t_max.push_back(std::numeric_limits<float>::infinity());
      log.time.push_back(0.0f);
      log.shadow.push_back(0);
    }
  for (auto _ : state) benchmark::DoNotOptimize(b.instant->rawTrace(log));
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(state.iterations() * log.origins.size()), benchmark::Counter::kIsRate);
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
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(state.iterations() * log.origins.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RawEmbreePathTracerRays)->Unit(benchmark::kMillisecond);

}  // namespace
