#include "leo/detect/background_activity_filter.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "leo/core/error.h"
#include "leo/core/time.h"

namespace leo::detect {

void BackgroundActivityFilterOptions::check() const {
  if (!(correlation_s > 0.0 && correlation_s <= 10.0))
    throw OptionError("correlation_s", "a time in (0, 10] s", fmt::format("{}", correlation_s));
  if (min_neighbours < 1 || min_neighbours > 8) throw OptionError("min_neighbours", "an integer in 1..8", std::to_string(min_neighbours));
}

eventcam::EventStream filterBackgroundActivity(const eventcam::EventStream& events, int width, int height,
                                               const BackgroundActivityFilterOptions& o, BackgroundActivityFilterCounts* counts) {
  o.check();
  if (counts) *counts = {};
  const auto w = static_cast<std::size_t>(width);
  // Each pixel's latest event time, in a frame one pixel wider on every side, so that the eight
  // neighbours of any pixel are read without a bounds test; the border never fires.
  const std::size_t stride = w + 2;
  constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::min() / 2;
  std::vector<std::int64_t> latest_ns(stride * (static_cast<std::size_t>(height) + 2), kNever);
  const std::int64_t tau_ns = secondsToNs(o.correlation_s);
  const std::ptrdiff_t neighbours[8] = {
      -static_cast<std::ptrdiff_t>(stride) - 1, -static_cast<std::ptrdiff_t>(stride), -static_cast<std::ptrdiff_t>(stride) + 1, -1, 1,
      static_cast<std::ptrdiff_t>(stride) - 1,  static_cast<std::ptrdiff_t>(stride),  static_cast<std::ptrdiff_t>(stride) + 1};
  eventcam::EventStream kept;
  for (const eventcam::Event& e : events) {
    const auto label = static_cast<std::size_t>(e.label) % BackgroundActivityFilterCounts::kLabels;
    if (counts) ++counts->in[label];
    if (e.x >= width || e.y >= height) continue;
    const std::size_t at = (static_cast<std::size_t>(e.y) + 1) * stride + e.x + 1;
    int support = 0;
    const std::int64_t* const here = latest_ns.data() + at;
    for (const std::ptrdiff_t d : neighbours) support += e.t_ns - here[d] <= tau_ns;
    // The pixel's own events do not support it (a hot pixel would pass itself), but its time is
    // kept whether it passes or not: noise next to noise is still correlated activity.
    latest_ns[at] = e.t_ns;
    if (support < o.min_neighbours) continue;
    kept.push_back(e);
    if (counts) ++counts->out[label];
  }
  return kept;
}

double backgroundActivityPassProbability(double rate_hz, const BackgroundActivityFilterOptions& o) {
  o.check();
  // Each neighbour fired within τ with probability p = 1 - e^(-r τ), independently: the pass is a
  // binomial tail.
  const double p = -std::expm1(-rate_hz * o.correlation_s);
  double below = 0.0, choose = 1.0;
  for (int k = 0; k < o.min_neighbours; ++k) {
    below += choose * std::pow(p, k) * std::pow(1.0 - p, 8 - k);
    choose = choose * (8 - k) / (k + 1);
  }
  return 1.0 - below;
}

}  // namespace leo::detect
