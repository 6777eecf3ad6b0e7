// Ground truth throughput: trajectory evaluation (FK) + exact ring conic + visibility per time sample.
#include <benchmark/benchmark.h>

#include "leo/sim/truth/ring_truth.h"
#include "leo/sim/config/scenario.h"

namespace {

void BM_GroundTruthPerTimeSample(benchmark::State& state) {
  const leo::sim::Scenario s = leo::sim::loadScenario(std::string(LEOSIM_SOURCE_DIR) + "/configs/scenarios/default.yaml");
  const leo::render::CameraModel cam(s.bench.camera);
  const double span = s.endTime() - s.startTime();
  std::int64_t i = 0;
  for (auto _ : state) {
    const double t = s.startTime() + span * static_cast<double>(i++ % 1000003) / 1000003.0;
    benchmark::DoNotOptimize(leo::sim::computeRingTruth(cam, s.camFromRingAt(t), s.bench.port));
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("items/s = ground-truth samples/s");
}
BENCHMARK(BM_GroundTruthPerTimeSample)->Iterations(1000000)->Unit(benchmark::kMicrosecond);

void BM_TrajectoryPoseOnly(benchmark::State& state) {
  const leo::sim::Scenario s = leo::sim::loadScenario(std::string(LEOSIM_SOURCE_DIR) + "/configs/scenarios/default.yaml");
  std::int64_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(s.camFromRingAt(s.endTime() * static_cast<double>(i++ % 1000) / 1000.0));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TrajectoryPoseOnly);

}  // namespace
