#pragma once
// Axis ticks at 1-2-5 steps (…, 0.1, 0.2, 0.5, 1, 2, 5, 10, …): the largest step that puts at least
// `min_ticks` ticks inside [lo, hi], so every axis reads at a glance and none is labelled only at its
// ends. Labels carry as many decimals as the step needs and no more.
#include <string>
#include <vector>

namespace leo::sim {

struct AxisTicks {
  double step = 1.0;
  std::vector<double> values;  // inside [lo, hi], increasing
  std::vector<std::string> labels;
};

// lo > hi is swapped; a range of zero width (or one that is not finite) is widened to a unit around it.
AxisTicks axisTicks(double lo, double hi, int min_ticks = 4);

}  // namespace leo::sim
