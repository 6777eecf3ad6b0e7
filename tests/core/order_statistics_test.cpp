// Quantiles by selection against quantiles of the sorted sample: numpy's type 7 and the lower
// order statistic, on small exact cases and on random samples of every size up to 60.
#include "leo/core/order_statistics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "leo/core/rng.h"

namespace leo {
namespace {

TEST(OrderStatistics, SmallSamplesGiveTheTextbookValues) {
  std::vector<double> odd{5, 1, 3}, even{4, 1, 3, 2}, one{7};
  EXPECT_EQ(interpolatedQuantile(odd, 0.5), 3.0);
  EXPECT_EQ(interpolatedQuantile(even, 0.5), 2.5);  // the middle two's mean
  EXPECT_EQ(interpolatedQuantile(even, 0.0), 1.0);
  EXPECT_EQ(interpolatedQuantile(even, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(interpolatedQuantile(even, 0.95), 3.85);  // numpy.quantile([1, 2, 3, 4], 0.95)
  EXPECT_EQ(lowerQuantile(even, 0.5), 2.0);
  EXPECT_EQ(lowerQuantile(even, 0.99), 3.0);
  EXPECT_EQ(interpolatedQuantile(one, 0.7), 7.0);
  std::vector<float> none;
  EXPECT_TRUE(std::isnan(lowerQuantile(none, 0.5)));
  EXPECT_TRUE(std::isnan(interpolatedQuantile(none, 0.5)));
}

TEST(OrderStatistics, SelectionEqualsTheSortedSample) {
  RandomSequence rng(21, RngStream::kTest);
  for (int n = 1; n <= 60; ++n)
    for (double q : {0.0, 0.1, 0.5, 0.95, 0.99, 1.0}) {
      std::vector<double> v(static_cast<size_t>(n));
      for (double& x : v) x = std::floor(rng.uniform(0.0, 20.0));  // ties too
      std::vector<double> sorted = v, a = v, b = v;
      std::sort(sorted.begin(), sorted.end());
      const double pos = q * (n - 1);
      const auto lo = static_cast<size_t>(std::floor(pos));
      const size_t hi = std::min(lo + 1, sorted.size() - 1);
      EXPECT_EQ(interpolatedQuantile(a, q), sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo])) << n << " " << q;
      EXPECT_EQ(lowerQuantile(b, q), sorted[lo]) << n << " " << q;
    }
}

}  // namespace
}  // namespace leo
