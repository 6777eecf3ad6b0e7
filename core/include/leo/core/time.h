#pragma once
// The one place seconds meet nanoseconds. Event times, render times and checkpoints are integer
// nanoseconds (exact, no drift over hours); configs and physics are in seconds.
#include <cmath>
#include <cstdint>

namespace leo {

inline constexpr double kNsPerSecond = 1e9;
inline constexpr double kSecondsPerNs = 1e-9;
// The longest time a file may give in seconds: ±1e9 s (31 years) keeps nanoseconds well inside int64.
inline constexpr double kMaxTimeS = 1e9;

// The whole steps of a period in a span, given span / period: 0.2 s at 400 Hz is 80 steps even when
// round-off makes the quotient 79.999999999.
inline double wholeSteps(double span_over_period) { return std::floor(span_over_period + 1e-9); }

// The nearest nanosecond.
inline std::int64_t secondsToNs(double t_s) { return std::llround(t_s * kNsPerSecond); }
inline double nsToSeconds(std::int64_t t_ns) { return static_cast<double>(t_ns) * kSecondsPerNs; }

// Event files keep microseconds (v2e's t_us, DV's timestamps): the nearest one, halves away from zero.
inline constexpr std::int64_t kNsPerMicrosecond = 1000;
inline constexpr std::int64_t nsToNearestMicroseconds(std::int64_t t_ns) {
  return (t_ns >= 0 ? t_ns + kNsPerMicrosecond / 2 : t_ns - kNsPerMicrosecond / 2) / kNsPerMicrosecond;
}
inline constexpr std::int64_t microsecondsToNs(std::int64_t t_us) { return t_us * kNsPerMicrosecond; }

}  // namespace leo
