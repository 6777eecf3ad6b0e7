#pragma once
// Counter-based random numbers (Philox4x64-10, Random123). A draw is a pure function of
// (seed, stream, i0, i1, i2, draw index), so results never depend on thread count or on the order in
// which work is scheduled: a pixel's samples are keyed by its coordinates, not by who renders it.
#include <Random123/philox.h>

#include <cmath>
#include <cstdint>

namespace leo {

// Streams keep modules' draws apart even when they use the same indices.
enum class RngStream : std::uint32_t {
  kTest = 0,
  kRender = 1,
  kDvsPixelParams = 2,
  kDvsNoise = 3,
  kApsNoise = 4,
  kRansac = 5,
  kTrajectory = 6,
  kDataset = 7,
  kTraining = 8,
  kAssets = 9,
};

class RandomSequence {
 public:
  using Philox = r123::Philox4x64;

  RandomSequence(std::uint64_t seed, RngStream stream, std::uint64_t i0 = 0, std::uint64_t i1 = 0, std::uint64_t i2 = 0)
      : key_{{seed, static_cast<std::uint64_t>(stream)}}, ctr_{{i0, i1, i2, 0}} {}

  std::uint64_t nextU64() {
    if (used_ == 4) refill();
    return block_.v[used_++];
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(nextU64() >> 11) * 0x1.0p-53; }
  // Uniform in (0, 1]: safe to take a logarithm of.
  double uniformPositive() { return 1.0 - uniform(); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform in [0, n) for n < 2^53 (indices, sample picks): the float path keeps it portable.
  std::uint64_t uniformInt(std::uint64_t n) {
    const auto k = static_cast<std::uint64_t>(uniform() * static_cast<double>(n));
    return k < n ? k : n - 1;
  }
  double normal() {
    // Box–Muller, one value per call: simpler to keep keyed than caching the pair.
    const double u1 = uniformPositive(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  double normal(double mean, double sigma) { return mean + sigma * normal(); }
  // Two independent standard normals from one Box–Muller draw (half the cost of two normal()s).
  void normalPair(double& a, double& b) {
    const double u1 = uniformPositive(), u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    a = r * std::cos(2.0 * M_PI * u2);
    b = r * std::sin(2.0 * M_PI * u2);
  }
  double exponential(double rate) { return -std::log(uniformPositive()) / rate; }
  // Poisson by inversion for small means, normal approximation with continuity correction above 50
  // (the error there is far below any photon- or event-count statistic we test).
  std::uint64_t poisson(double mean);

 private:
  void refill() {
    block_ = Philox()(ctr_, key_);
    ++ctr_.v[3];
    used_ = 0;
  }
  Philox::key_type key_;
  Philox::ctr_type ctr_;
  Philox::ctr_type block_{};
  int used_ = 4;
};

inline std::uint64_t RandomSequence::poisson(double mean) {
  if (mean <= 0.0) return 0;
  if (mean > 50.0) {
    const double x = std::floor(normal(mean, std::sqrt(mean)) + 0.5);
    return x < 0.0 ? 0 : static_cast<std::uint64_t>(x);
  }
  const double limit = std::exp(-mean);
  double p = uniformPositive();
  std::uint64_t k = 0;
  while (p > limit) {
    p *= uniformPositive();
    ++k;
  }
  return k;
}

}  // namespace leo
