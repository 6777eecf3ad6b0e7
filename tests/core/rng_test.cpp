#include "leo/core/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

namespace leo {
namespace {

// Draws of one "pixel" (index i) regardless of who computes it.
double drawFor(std::uint64_t seed, std::uint64_t i) {
  RandomSequence r(seed, RngStream::kTest, i, 7, 3);
  double acc = 0.0;
  for (int k = 0; k < 9; ++k) acc += r.uniform() * (k + 1);  // crosses a Philox block boundary
  return acc;
}

TEST(CounterRng, SameKeyGivesSameSequence) {
  RandomSequence a(42, RngStream::kRender, 1, 2, 3), b(42, RngStream::kRender, 1, 2, 3);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.nextU64(), b.nextU64());
}

TEST(CounterRng, StreamsSeedsAndIndicesAreIndependent) {
  const std::uint64_t base = RandomSequence(42, RngStream::kRender, 1, 2, 3).nextU64();
  EXPECT_NE(base, RandomSequence(43, RngStream::kRender, 1, 2, 3).nextU64());
  EXPECT_NE(base, RandomSequence(42, RngStream::kDvsNoise, 1, 2, 3).nextU64());
  EXPECT_NE(base, RandomSequence(42, RngStream::kRender, 2, 2, 3).nextU64());
  EXPECT_NE(base, RandomSequence(42, RngStream::kRender, 1, 2, 4).nextU64());
}

TEST(CounterRng, ResultsDoNotDependOnThreadCountOrOrder) {
  constexpr std::uint64_t kItems = 20000;
  std::vector<double> serial(kItems), threaded(kItems);
  for (std::uint64_t i = 0; i < kItems; ++i) serial[i] = drawFor(5, i);
  for (unsigned threads : {2u, 3u, 8u}) {
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        // Interleaved and reversed: a different order from the serial loop.
        for (std::uint64_t k = 0; k < kItems; ++k) {
          const std::uint64_t i = kItems - 1 - k;
          if (i % threads == t) threaded[i] = drawFor(5, i);
        }
      });
    for (auto& th : pool) th.join();
    EXPECT_EQ(serial, threaded) << threads << " threads";
  }
}

TEST(CounterRng, UniformMomentsMatch) {
  RandomSequence r(1, RngStream::kTest);
  constexpr int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u, sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(var, 1.0 / 12, 0.002);
}

TEST(CounterRng, NormalMomentsMatch) {
  RandomSequence r(2, RngStream::kTest);
  constexpr int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal(3.0, 2.0);
    sum += x, sum2 += x * x;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 3.0, 5 * 2.0 / std::sqrt(n));
  EXPECT_NEAR(var, 4.0, 4.0 * 5 * std::sqrt(2.0 / n));
}

TEST(CounterRng, PoissonMeanEqualsVarianceAcrossRegimes) {
  for (double mean : {0.3, 4.0, 30.0, 400.0}) {
    RandomSequence r(3, RngStream::kTest, static_cast<std::uint64_t>(mean * 10));
    constexpr int n = 100000;
    double sum = 0.0, sum2 = 0.0;
    for (int i = 0; i < n; ++i) {
      const double k = static_cast<double>(r.poisson(mean));
      sum += k, sum2 += k * k;
    }
    const double m = sum / n, v = sum2 / n - m * m;
    EXPECT_NEAR(m, mean, 5 * std::sqrt(mean / n)) << mean;
    EXPECT_NEAR(v / mean, 1.0, 0.03) << mean;
  }
}

}  // namespace
}  // namespace leo
