#pragma once
// Where a path's random numbers come from. Two families, chosen per render:
//  - independent: Philox draws keyed by (seed, pixel, sample), as every module's randomness is;
//  - sobol: Owen-scrambled Sobol' points (Burley 2020, "Practical Hash-based Owen Scrambling"),
//    one shuffled (0, 2)-sequence per pair of dimensions ("padded", as pbrt-v4's PaddedSobolSampler),
//    scrambled by hashes of (seed, pixel, dimension).
// Both are pure functions of (seed, pixel, sample, dimension): a pixel that sees the same thing in
// two frames gives bit-identical values, and no result depends on the thread count. Sobol' points
// fill the pixel and the first bounce's light and lobe domains evenly, so edges, glints and area
// lights converge faster than with independent draws, and any prefix of a pixel's samples is well
// spread, which adaptive sampling needs (it stops each pixel after a different count).
#include <Eigen/Core>
#include <cstdint>

#include "leo/core/rng.h"

namespace leo::render {

enum class SamplerKind { kIndependent, kSobol };

namespace sobol_detail {

inline std::uint32_t reverseBits(std::uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
  return (x >> 16) | (x << 16);
}

// Laine and Karras' hash, applied to bit-reversed values: an Owen scramble in base 2, where each
// bit is flipped by a function of the bits above it only (Burley 2020, fig. 4).
inline std::uint32_t laineKarras(std::uint32_t x, std::uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}
inline std::uint32_t nestedUniformScramble(std::uint32_t x, std::uint32_t seed) { return reverseBits(laineKarras(reverseBits(x), seed)); }

// The first two Sobol' dimensions: van der Corput, and the one whose direction numbers follow
// v_{k+1} = v_k ^ (v_k >> 1). Together they form a (0, 2)-sequence: every power-of-two prefix puts
// one point in each elementary interval of the unit square.
inline std::uint32_t sobolDim0(std::uint32_t index) { return reverseBits(index); }
// Bit by bit: the definition, kept for the tables below and for the test that holds them to it.
constexpr std::uint32_t sobolDim1BitByBit(std::uint32_t index) {
  std::uint32_t result = 0, v = 0x80000000u;
  for (; index != 0; index >>= 1, v ^= v >> 1)
    if (index & 1u) result ^= v;
  return result;
}
// The point is linear over GF(2) in the index's bits, so each byte's share can be looked up: four
// lookups instead of a loop over the 32 bits of a scrambled index, whose branches the CPU cannot
// predict (that loop was an eighth of a converged frame's time).
struct SobolDim1Tables {
  std::uint32_t byte[4][256] = {};
  constexpr SobolDim1Tables() {
    for (std::uint32_t b = 0; b < 4; ++b)
      for (std::uint32_t x = 0; x < 256; ++x) byte[b][x] = sobolDim1BitByBit(x << (8 * b));
  }
};
inline constexpr SobolDim1Tables kSobolDim1Tables{};
inline std::uint32_t sobolDim1(std::uint32_t index) {
  const auto& t = kSobolDim1Tables.byte;
  return t[0][index & 0xffu] ^ t[1][(index >> 8) & 0xffu] ^ t[2][(index >> 16) & 0xffu] ^ t[3][index >> 24];
}

inline std::uint32_t mix32(std::uint64_t x) {
  // SplitMix64's finaliser, folded to 32 bits: seeds for the scrambles of each dimension.
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  x ^= x >> 31;
  return static_cast<std::uint32_t>(x ^ (x >> 32));
}

inline double toUnit(std::uint32_t x) { return static_cast<double>(x) * 0x1.0p-32; }

}  // namespace sobol_detail

// The random numbers of one sample of one pixel, dimension after dimension.
class PathSampler {
 public:
  PathSampler(SamplerKind kind, std::uint64_t seed, std::uint64_t pixel_index, std::uint64_t sample_index)
      : kind_(kind),
        rng_(seed, RngStream::kRender, pixel_index, sample_index),
        pixel_key_(static_cast<std::uint64_t>(sobol_detail::mix32(seed * 0x9e3779b97f4a7c15ull + pixel_index)) << 32 |
                   sobol_detail::mix32(pixel_index ^ (seed << 17))),
        sample_(static_cast<std::uint32_t>(sample_index)) {}

  SamplerKind kind() const { return kind_; }
  double get1D() {
    if (kind_ == SamplerKind::kIndependent) return rng_.uniform();
    const std::uint32_t seed = dimensionSeed();
    const std::uint32_t index = sobol_detail::nestedUniformScramble(sample_, sobol_detail::mix32(seed ^ 0x5bd1e995u));
    return sobol_detail::toUnit(sobol_detail::nestedUniformScramble(sobol_detail::sobolDim0(index), seed));
  }
  Eigen::Vector2d get2D() {
    if (kind_ == SamplerKind::kIndependent) {
      const double u0 = rng_.uniform();
      return {u0, rng_.uniform()};
    }
    const std::uint32_t seed = dimensionSeed();
    const std::uint32_t index = sobol_detail::nestedUniformScramble(sample_, sobol_detail::mix32(seed ^ 0x5bd1e995u));
    return {
        sobol_detail::toUnit(sobol_detail::nestedUniformScramble(sobol_detail::sobolDim0(index), sobol_detail::mix32(seed ^ 0x68e31da4u))),
        sobol_detail::toUnit(sobol_detail::nestedUniformScramble(sobol_detail::sobolDim1(index), sobol_detail::mix32(seed ^ 0xb5297a4du)))};
  }

 private:
  std::uint32_t dimensionSeed() { return sobol_detail::mix32(pixel_key_ + 0x9e3779b97f4a7c15ull * ++dimension_); }

  SamplerKind kind_;
  RandomSequence rng_;
  std::uint64_t pixel_key_;
  std::uint32_t sample_;
  std::uint64_t dimension_ = 0;
};

}  // namespace leo::render
