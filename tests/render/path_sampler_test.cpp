// The Owen-scrambled Sobol' sampler: the stratification that makes it worth having, per pixel and
// per dimension, and the keying that makes frames reproducible.
#include "leo/render/path_sampler.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace leo::render {
namespace {

std::vector<Eigen::Vector2d> points2D(std::uint64_t pixel, int n, int dimension_pairs_before = 0) {
  std::vector<Eigen::Vector2d> out;
  for (int s = 0; s < n; ++s) {
    PathSampler p(SamplerKind::kSobol, 7, pixel, static_cast<std::uint64_t>(s));
    for (int d = 0; d < dimension_pairs_before; ++d) p.get2D();
    out.push_back(p.get2D());
  }
  return out;
}

TEST(PathSampler, SobolSecondDimensionByTablesIsTheBitByBitDefinition) {
  // Every single bit (the direction numbers), and a spread of scrambled-looking indices.
  for (int b = 0; b < 32; ++b) EXPECT_EQ(sobol_detail::sobolDim1(1u << b), sobol_detail::sobolDim1BitByBit(1u << b)) << b;
  std::uint32_t x = 0x12345678u;
  for (int k = 0; k < 100000; ++k) {
    x = x * 1664525u + 1013904223u;
    ASSERT_EQ(sobol_detail::sobolDim1(x), sobol_detail::sobolDim1BitByBit(x)) << x;
  }
  EXPECT_EQ(sobol_detail::sobolDim1(0xffffffffu), sobol_detail::sobolDim1BitByBit(0xffffffffu));
}

TEST(PathSampler, SobolPairsAreZeroTwoNetsInEveryPowerOfTwoPrefix) {
  // A (0, 2)-net in base 2: 2^m points, one in each of the 2^m elementary rectangles of every shape
  // 2^a × 2^(m-a). Owen scrambling keeps this; independent points almost never have it.
  for (int dims_before : {0, 1, 5}) {
    for (int m : {2, 4, 6}) {
      const int n = 1 << m;
      const auto pts = points2D(12345, n, dims_before);
      for (int a = 0; a <= m; ++a) {
        std::set<std::pair<int, int>> cells;
        for (const auto& p : pts) {
          ASSERT_GE(p.x(), 0.0);
          ASSERT_LT(p.x(), 1.0);
          cells.insert({static_cast<int>(p.x() * (1 << a)), static_cast<int>(p.y() * (1 << (m - a)))});
        }
        EXPECT_EQ(cells.size(), static_cast<size_t>(n)) << "m = " << m << ", a = " << a << ", dimension pair " << dims_before;
      }
    }
  }
}

TEST(PathSampler, OneDimensionalSamplesFillEveryInterval) {
  std::set<int> cells;
  for (int s = 0; s < 32; ++s) {
    PathSampler p(SamplerKind::kSobol, 7, 99, static_cast<std::uint64_t>(s));
    p.get2D();
    cells.insert(static_cast<int>(p.get1D() * 32));
  }
  EXPECT_EQ(cells.size(), 32u);
}

TEST(PathSampler, SamplesAreAPureFunctionOfSeedPixelSampleAndDimension) {
  PathSampler a(SamplerKind::kSobol, 3, 10, 5), b(SamplerKind::kSobol, 3, 10, 5);
  for (int d = 0; d < 20; ++d) EXPECT_EQ(a.get1D(), b.get1D());
  // Other pixels and seeds are scrambled differently.
  PathSampler c(SamplerKind::kSobol, 3, 11, 5), e(SamplerKind::kSobol, 4, 10, 5), f(SamplerKind::kSobol, 3, 10, 5);
  EXPECT_NE(c.get2D(), f.get2D());
  PathSampler g(SamplerKind::kSobol, 3, 10, 5);
  EXPECT_NE(e.get2D(), g.get2D());
}

TEST(PathSampler, ScrambledPointsAreUniformOverPixels) {
  // The first point of each of 20,000 pixels: a chi-square test over 10 × 10 cells (99 degrees of
  // freedom; the 99.9 % quantile is 148.2).
  std::vector<int> counts(100, 0);
  const int pixels = 20000;
  for (int i = 0; i < pixels; ++i) {
    PathSampler p(SamplerKind::kSobol, 1, static_cast<std::uint64_t>(i), 0);
    const Eigen::Vector2d u = p.get2D();
    ++counts[static_cast<size_t>(static_cast<int>(u.x() * 10) * 10 + static_cast<int>(u.y() * 10))];
  }
  double chi2 = 0.0;
  const double expected = pixels / 100.0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 148.2);
}

TEST(PathSampler, IndependentKindDrawsThePhiloxSequence) {
  PathSampler p(SamplerKind::kIndependent, 5, 8, 2);
  RandomSequence r(5, RngStream::kRender, 8, 2);
  EXPECT_EQ(p.get1D(), r.uniform());
  const Eigen::Vector2d u = p.get2D();
  EXPECT_EQ(u.x(), r.uniform());
  EXPECT_EQ(u.y(), r.uniform());
}

}  // namespace
}  // namespace leo::render
