// The background-activity filter against what it must do exactly: a sweeping edge's events pass
// but for the first column's, a lone pixel's never; and against probability: Poisson noise passes
// at the binomial tail of its neighbours' rate, for k = 1 and k = 2.
#include "leo/detect/background_activity_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "leo/core/error.h"
#include "leo/core/rng.h"
#include "leo/core/time.h"

namespace leo::detect {
namespace {

using eventcam::Event;
using eventcam::EventLabel;
using eventcam::EventStream;

BackgroundActivityFilterOptions options(double correlation_s, int min_neighbours) {
  BackgroundActivityFilterOptions o;
  o.enabled = true;
  o.correlation_s = correlation_s;
  o.min_neighbours = min_neighbours;
  return o;
}

TEST(BackgroundActivityFilter, PassesASweepingEdgeButItsFirstColumn) {
  // A vertical edge crossing a 40 × 30 sensor, one column every 200 µs, each column's rows in
  // time order: from the second column on every event has three neighbours in the column before
  // (two on the top and bottom rows) within 1 ms, and the first column only its row above.
  const int width = 40, height = 30;
  EventStream edge;
  for (int x = 0; x < width; ++x)
    for (int y = 0; y < height; ++y)
      edge.push_back({1'000'000 + x * 200'000, static_cast<std::uint16_t>(x), static_cast<std::uint16_t>(y), 1, EventLabel::kSignal});
  for (const int k : {1, 2}) {
    BackgroundActivityFilterCounts counts;
    const EventStream kept = filterBackgroundActivity(edge, width, height, options(0.001, k), &counts);
    // k = 1: the first column's rows below the first have the row above; k = 2: none of it passes.
    const std::size_t first_column_kept = k == 1 ? height - 1 : 0;
    EXPECT_EQ(kept.size(), static_cast<std::size_t>((width - 1) * height) + first_column_kept) << "k = " << k;
    EXPECT_EQ(counts.in[0], width * height);
    EXPECT_EQ(counts.out[0], static_cast<std::int64_t>(kept.size()));
    for (const Event& e : kept) EXPECT_TRUE(e.x > 0 || (k == 1 && e.y > 0));
  }
  // Columns 2 ms apart are past a 1 ms correlation: only the within-column support is left.
  for (Event& e : edge) e.t_ns = 1'000'000 + e.x * 2'000'000;
  EXPECT_EQ(filterBackgroundActivity(edge, width, height, options(0.001, 2)).size(), 0u);
}

TEST(BackgroundActivityFilter, NeverPassesALonePixelOrEventsOffTheSensor) {
  EventStream hot;
  for (int i = 0; i < 100; ++i) hot.push_back({i * 1000, 5, 5, 1, EventLabel::kHot});  // its own events every µs
  hot.push_back({200'000, 10, 0, 1, EventLabel::kSignal});                             // off a 10-wide sensor
  EXPECT_TRUE(filterBackgroundActivity(hot, 10, 10, options(0.01, 1)).empty());
}

TEST(BackgroundActivityFilter, PoissonNoisePassesAtTheBinomialTail) {
  // Independent Poisson noise at r per pixel on a 64 × 64 sensor for 2 s, in time order. Interior
  // pixels' events after the first τ pass with probability P(Binomial(8, 1 - e^(-r τ)) >= k).
  const int side = 64;
  const double rate_hz = 10.0, duration_s = 2.0;
  RandomSequence rng(21, RngStream::kTest);
  EventStream noise;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x)
      for (double t = rng.exponential(rate_hz); t < duration_s; t += rng.exponential(rate_hz))
        noise.push_back({secondsToNs(t), static_cast<std::uint16_t>(x), static_cast<std::uint16_t>(y), 1, EventLabel::kShot});
  std::sort(noise.begin(), noise.end(), eventcam::eventBefore);
  for (const auto& [tau_s, k] : {std::pair{0.005, 1}, std::pair{0.02, 2}, std::pair{0.05, 3}}) {
    const BackgroundActivityFilterOptions o = options(tau_s, k);
    const EventStream kept = filterBackgroundActivity(noise, side, side, o);
    auto counted = [&](const Event& e) { return e.x > 0 && e.y > 0 && e.x < side - 1 && e.y < side - 1 && e.t_ns > secondsToNs(tau_s); };
    const double trials = static_cast<double>(std::count_if(noise.begin(), noise.end(), counted));
    const double passed = static_cast<double>(std::count_if(kept.begin(), kept.end(), counted));
    const double p = backgroundActivityPassProbability(rate_hz, o);
    // Neighbouring tests share events, so the binomial spread is a lower bound: 5 σ of it.
    EXPECT_NEAR(passed / trials, p, 5.0 * std::sqrt(p * (1.0 - p) / trials)) << "tau " << tau_s << " k " << k;
  }
  // The measured DAVIS346's 10 Hz at the shipped 5 ms: a third for k = 1, 6 % for k = 2.
  EXPECT_NEAR(backgroundActivityPassProbability(10.0, options(0.005, 1)), 1.0 - std::exp(-0.4), 1e-12);
  EXPECT_NEAR(backgroundActivityPassProbability(10.0, options(0.005, 2)),
              1.0 - std::exp(-0.4) - 8.0 * (1.0 - std::exp(-0.05)) * std::exp(-0.35), 1e-12);
}

TEST(BackgroundActivityFilter, BadOptionsNameTheKey) {
  for (const auto& [o, field] : {std::pair{options(0.0, 2), "correlation_s"}, std::pair{options(11.0, 2), "correlation_s"},
                                 std::pair{options(0.005, 0), "min_neighbours"}, std::pair{options(0.005, 9), "min_neighbours"}}) {
    try {
      (void)filterBackgroundActivity({}, 10, 10, o);
      ADD_FAILURE() << field;
    } catch (const OptionError& e) {
      EXPECT_EQ(e.field(), field);
    }
  }
}

}  // namespace
}  // namespace leo::detect
