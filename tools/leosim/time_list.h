#pragma once
#include <string>
#include <vector>

namespace leo::cli {

// "--times" values: "START:STOP:STEP" (STOP included when it lands on a step) or "t1,t2,...".
// Throws InputError naming the flag and the value.
std::vector<double> parseTimeList(const std::string& flag, const std::string& text);
// Every 1/rate_hz from start to end (end included).
std::vector<double> timesAtRate(double start_s, double end_s, double rate_hz);

}  // namespace leo::cli
