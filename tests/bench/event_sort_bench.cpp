// The frame sort of the DVS emulator on batches like its frames': events spread uniformly over a
// 1 ms interval, as shot noise and leak give them, in one batch per sensor row as the emulator
// passes them, at the measured sensor's ~880 a frame and a moving ring's tens of thousands; events/s.
#include <benchmark/benchmark.h>

#include <vector>

#include "leo/core/rng.h"
#include "leo/eventcam/event_sort.h"

namespace {

void BM_EventSortFrameBatch(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  leo::RandomSequence rng(5, leo::RngStream::kTest);
  std::vector<leo::eventcam::EventStream> rows(260);
  for (std::size_t i = 0; i < n; ++i) {
    leo::eventcam::Event e;
    e.t_ns = 1'000'000'000 + static_cast<std::int64_t>(rng.uniformInt(1'000'000));
    e.x = static_cast<std::uint16_t>(rng.uniformInt(346));
    e.y = static_cast<std::uint16_t>(rng.uniformInt(260));
    e.polarity = rng.uniform() < 0.5 ? 1 : -1;
    rows[e.y].push_back(e);
  }
  leo::eventcam::EventSorter sorter;
  leo::eventcam::EventStream sorted;
  for (auto _ : state) {
    sorted.clear();
    for (const auto& row : rows) sorted.insert(sorted.end(), row.begin(), row.end());  // as the emulator gathers them
    sorter.sort(sorted.data(), sorted.data() + sorted.size());
    benchmark::DoNotOptimize(sorted.data());
  }
  state.counters["events_per_s"] = benchmark::Counter(static_cast<double>(state.iterations() * n), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EventSortFrameBatch)->Arg(880)->Arg(30000);

}  // namespace
