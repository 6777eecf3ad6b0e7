#pragma once
// The one place seconds meet nanoseconds. Event times, render times and checkpoints are integer
// nanoseconds (exact, no drift over hours); configs and physics are in seconds.
#include <cmath>
#include <cstdint>

namespace leo {

inline constexpr double kNsPerSecond = 1e9;
inline constexpr double kSecondsPerNs = 1e-9;

// The nearest nanosecond.
inline std::int64_t secondsToNs(double t_s) { return std::llround(t_s * kNsPerSecond); }
inline double nsToSeconds(std::int64_t t_ns) { return static_cast<double>(t_ns) * kSecondsPerNs; }

}  // namespace leo
