#pragma once
// The upper tail of the chi-square distribution, for tests that compare counts with a model.
#include <cmath>

namespace leo::testing {

// P(χ² ≥ chi2) for k degrees of freedom (Wilson–Hilferty; accurate to ~1e-3 for k > 10).
inline double chiSquareTail(double chi2, int k) {
  const double z = (std::cbrt(chi2 / k) - (1.0 - 2.0 / (9.0 * k))) / std::sqrt(2.0 / (9.0 * k));
  return 0.5 * std::erfc(z / std::sqrt(2.0));
}

}  // namespace leo::testing
