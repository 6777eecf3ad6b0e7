#pragma once
// Quantiles of a sample by selection (std::nth_element, O(n)), for the figures leosim reports:
// interpolatedQuantile is numpy's default (Hyndman & Fan type 7: linear between the order statistics
// around q (n − 1), so the median of an even count is the mean of the middle two);
// lowerQuantile is the order statistic at ⌊q (n − 1)⌋, a value of the sample itself, for a pace or
// threshold that must be one the data holds. Both reorder v and are NaN for an empty one.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace leo {

template <class T>
double lowerQuantile(std::vector<T>& v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto k = static_cast<std::ptrdiff_t>(std::floor(q * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return static_cast<double>(v[static_cast<std::size_t>(k)]);
}

template <class T>
double interpolatedQuantile(std::vector<T>& v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto k = static_cast<std::ptrdiff_t>(std::floor(pos));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  const double lo = static_cast<double>(v[static_cast<std::size_t>(k)]);
  if (static_cast<std::size_t>(k) + 1 >= v.size()) return lo;
  // The next order statistic is the least of those nth_element left above position k.
  const double hi = static_cast<double>(*std::min_element(v.begin() + k + 1, v.end()));
  return lo + (pos - static_cast<double>(k)) * (hi - lo);
}

}  // namespace leo
