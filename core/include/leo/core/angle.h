#pragma once
// Angle units. Configs and CSV columns speak degrees (`_deg`), the code computes in radians
// (`_rad`); every conversion goes through these two, so a unit slip has one place to hide.
#include <cmath>

namespace leo {

inline constexpr double kRadiansPerDegree = M_PI / 180.0;

constexpr double radiansFromDegrees(double degrees) { return degrees * kRadiansPerDegree; }
constexpr double degreesFromRadians(double radians) { return radians / kRadiansPerDegree; }

}  // namespace leo
