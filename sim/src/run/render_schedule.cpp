#include "leo/sim/run/render_schedule.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "leo/core/error.h"
#include "leo/core/time.h"
#include "leo/core/order_statistics.h"
#include "leo/eventcam/dvs.h"

namespace leo::sim {

void TimeSamplingOptions::check() const {
  if (!(rate_hz > 0.0 && rate_hz <= 1e6)) throw OptionError("render_rate_hz", "a number in (0, 1e6]", fmt::format("{}", rate_hz));
  if (!(min_rate_hz > 0.0)) throw OptionError("min_rate_hz", "a number > 0", fmt::format("{}", min_rate_hz));
  if (!(max_rate_hz >= min_rate_hz && max_rate_hz <= 1e6))
    throw OptionError("max_rate_hz", fmt::format("a number in [min_rate_hz = {}, 1e6]", min_rate_hz), fmt::format("{}", max_rate_hz));
  if (!(max_log_change > 0.0)) throw OptionError("max_log_change", "a number > 0", fmt::format("{}", max_log_change));
  if (!(quantile > 0.0 && quantile <= 1.0)) throw OptionError("change_quantile", "a number in (0, 1]", fmt::format("{}", quantile));
}

double logChangeRatePerS(const std::vector<float>& lux0, const std::vector<float>& lux1, double dt_s, double dark_lux, double quantile) {
  if (lux0.size() != lux1.size() || lux0.empty() || !(dt_s > 0.0)) return 0.0;
  std::vector<float> rate(lux0.size());
  for (size_t i = 0; i < rate.size(); ++i)
    rate[i] =
        static_cast<float>(std::abs(eventcam::photoreceptorLog(lux1[i], dark_lux) - eventcam::photoreceptorLog(lux0[i], dark_lux)) / dt_s);
  return lowerQuantile(rate, quantile);
}

double motionLogChangeRatePerS(const std::vector<float>& lux, const std::vector<float>& motion, int w, int h, double dark_lux,
                               double quantile) {
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  if (lux.size() != n || motion.size() != 2 * n || w < 3 || h < 3) return 0.0;
  std::vector<float> log_e(n);
  for (size_t i = 0; i < n; ++i) log_e[i] = static_cast<float>(eventcam::photoreceptorLog(lux[i], dark_lux));
  std::vector<float> rate;
  rate.reserve(n);
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      const size_t i = static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x);
      const double gx = 0.5 * static_cast<double>(log_e[i + 1] - log_e[i - 1]);
      const double gy = 0.5 * static_cast<double>(log_e[i + static_cast<size_t>(w)] - log_e[i - static_cast<size_t>(w)]);
      rate.push_back(static_cast<float>(std::abs(gx * static_cast<double>(motion[2 * i]) + gy * static_cast<double>(motion[2 * i + 1]))));
    }
  return lowerQuantile(rate, quantile);
}

double pacingLogRatePerS(double from_motion_per_s, const std::vector<float>* last_lux, const std::vector<float>& lux, double dt_s,
                         double dark_lux, double quantile) {
  const double from_frames = last_lux ? logChangeRatePerS(*last_lux, lux, dt_s, dark_lux, quantile) : 0.0;
  return std::max(from_motion_per_s, from_frames);
}

const char* renderReasonName(RenderReason r) {
  switch (r) {
    case RenderReason::kStart: return "start";
    case RenderReason::kRate: return "fixed_rate";
    case RenderReason::kAdaptive: return "adaptive";
    case RenderReason::kMinRate: return "adaptive_min_rate";
    case RenderReason::kMaxRate: return "adaptive_max_rate";
    case RenderReason::kForced: return "aps_or_checkpoint";
  }
  return "?";
}

RenderSchedule::RenderSchedule(const TimeSamplingOptions& options, std::int64_t start_ns, std::int64_t end_ns,
                               std::vector<std::int64_t> forced_ns)
    : o_(options), start_ns_(start_ns), end_ns_(end_ns), forced_(std::move(forced_ns)) {
  o_.check();
  forced_.push_back(end_ns);
  std::sort(forced_.begin(), forced_.end());
  forced_.erase(std::unique(forced_.begin(), forced_.end()), forced_.end());
  forced_.erase(std::remove_if(forced_.begin(), forced_.end(), [&](std::int64_t t) { return t <= start_ns || t > end_ns; }), forced_.end());
}

bool RenderSchedule::next(std::int64_t t_ns, double log_rate_per_s, std::int64_t& next_ns, RenderReason& why) const {
  if (t_ns >= end_ns_) return false;
  std::int64_t candidate;
  if (!o_.adaptive) {
    // By index from the start, so rounding never accumulates.
    const double k = std::floor(nsToSeconds(t_ns - start_ns_) * o_.rate_hz + 1e-6) + 1.0;
    candidate = start_ns_ + std::llround(k / o_.rate_hz * kNsPerSecond);
    why = RenderReason::kRate;
  } else {
    double dt = log_rate_per_s > 0.0 ? o_.max_log_change / log_rate_per_s : 1.0 / o_.min_rate_hz;
    why = RenderReason::kAdaptive;
    if (dt >= 1.0 / o_.min_rate_hz) dt = 1.0 / o_.min_rate_hz, why = RenderReason::kMinRate;
    if (dt <= 1.0 / o_.max_rate_hz) dt = 1.0 / o_.max_rate_hz, why = RenderReason::kMaxRate;
    candidate = t_ns + std::max<std::int64_t>(1, secondsToNs(dt));
  }
  const auto f = std::upper_bound(forced_.begin(), forced_.end(), t_ns);
  if (f != forced_.end() && *f <= candidate) {
    candidate = *f;
    why = RenderReason::kForced;
  }
  next_ns = std::min(candidate, end_ns_);
  if (next_ns == end_ns_ && candidate > end_ns_) why = RenderReason::kForced;
  return true;
}

}  // namespace leo::sim
