#include "leo/sim/io/axis_ticks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace leo::sim {
namespace {

// Ticks at multiples of step inside [lo, hi], with a tolerance of a millionth of a step so that a
// range ending on a tick (0 to 1.5) keeps it despite rounding.
std::vector<double> ticksAt(double lo, double hi, double step) {
  const double eps = 1e-6;
  const double first = std::ceil(lo / step - eps), last = std::floor(hi / step + eps);
  std::vector<double> v;
  for (double k = first; k <= last && v.size() < 1000; ++k) v.push_back(k * step == 0.0 ? 0.0 : k * step);
  return v;
}

std::string label(double v, double step, double magnitude) {
  if (magnitude >= 1e6 || step < 1e-4) return fmt::format("{:.3g}", v);
  constexpr double kLogRoundingSlack = 1e-9;  // log10(0.1) may come out a hair below -1
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + kLogRoundingSlack)));
  return fmt::format("{:.{}f}", v, decimals);
}

}  // namespace

AxisTicks axisTicks(double lo, double hi, int min_ticks) {
  if (lo > hi) std::swap(lo, hi);
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0.0, hi = 1.0;
  if (hi - lo <= std::abs(hi) * 1e-12) {
    const double half = lo == 0.0 ? 0.5 : 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(lo))));
    lo -= half, hi += half;
  }
  min_ticks = std::max(2, min_ticks);
  AxisTicks t;
  // From a step wider than the range down to the first 1-2-5 step that gives enough ticks.
  for (int exponent = static_cast<int>(std::ceil(std::log10(hi - lo))); exponent > -320; --exponent) {
    bool done = false;
    for (const double mantissa : {5.0, 2.0, 1.0}) {
      const double step = mantissa * std::pow(10.0, exponent);
      std::vector<double> values = ticksAt(lo, hi, step);
      if (static_cast<int>(values.size()) >= min_ticks) {
        t.step = step, t.values = std::move(values), done = true;
        break;
      }
    }
    if (done) break;
  }
  const double magnitude = std::max(std::abs(lo), std::abs(hi));
  for (const double v : t.values) t.labels.push_back(label(v, t.step, magnitude));
  return t;
}

}  // namespace leo::sim
