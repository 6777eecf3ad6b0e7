// Axis ticks for the PNG plots: 1-2-5 steps, at least four inside any range, labels as exact as the step.
#include "leo/sim/io/axis_ticks.h"
#include "leo/sim/io/time_series_plot.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {
using leo::sim::axisTicks;

bool isOneTwoFive(double step) {
  const double exponent = std::floor(std::log10(step) + 1e-9);
  const double mantissa = step / std::pow(10.0, exponent);
  return std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9;
}

TEST(AxisTicks, AwkwardRangesGetFourToElevenTicksAtOneTwoFiveSteps) {
  // The default run's time axis (first APS exposure to the end), percentages, errors, a narrow
  // window far from zero, negative and tiny ranges, a range given backwards, and a huge one.
  const std::pair<double, double> ranges[] = {{0.00025, 1.5}, {0, 100},   {0, 2.81},     {0, 7.3},       {-3.7, -3.2}, {1e5, 1e5 + 3},
                                              {0, 1e-9},      {0.2, 0.3}, {99.5, 100.5}, {1.5, 0.00025}, {0, 1.3e5},   {-1, 1}};
  for (const auto& [lo, hi] : ranges) {
    SCOPED_TRACE(::testing::Message() << "[" << lo << ", " << hi << "]");
    const auto t = axisTicks(lo, hi);
    EXPECT_GE(t.values.size(), 4u);
    EXPECT_LE(t.values.size(), 11u);
    EXPECT_TRUE(isOneTwoFive(t.step)) << t.step;
    ASSERT_EQ(t.labels.size(), t.values.size());
    for (size_t k = 0; k < t.values.size(); ++k) {
      EXPECT_GE(t.values[k], std::min(lo, hi) - 1e-6 * t.step);
      EXPECT_LE(t.values[k], std::max(lo, hi) + 1e-6 * t.step);
      if (k == 0) continue;
      constexpr double kRelativeSlack = 1e-9;
      EXPECT_NEAR(t.values[k] - t.values[k - 1], t.step, kRelativeSlack * t.step);
      EXPECT_NE(t.labels[k], t.labels[k - 1]);  // labels as exact as the step
    }
  }
}

TEST(AxisTicks, LabelsNameTheTicksWithTheDecimalsTheStepNeeds) {
  const auto time = axisTicks(0.00025, 1.5);
  EXPECT_DOUBLE_EQ(time.step, 0.2);
  EXPECT_EQ(time.labels.front(), "0.2");
  EXPECT_EQ(time.labels.back(), "1.4");
  const auto percent = axisTicks(0, 100);
  EXPECT_DOUBLE_EQ(percent.step, 20);
  EXPECT_EQ(percent.labels, (std::vector<std::string>{"0", "20", "40", "60", "80", "100"}));
  const auto narrow = axisTicks(-3.7, -3.2);
  EXPECT_DOUBLE_EQ(narrow.step, 0.1);
  EXPECT_EQ(narrow.labels.front(), "-3.7");
}

TEST(AxisTicks, AZeroWidthRangeIsWidenedAroundItsValue) {
  const auto zero = axisTicks(0, 0);
  EXPECT_GE(zero.values.size(), 4u);
  EXPECT_LE(zero.values.front(), 0.0);
  EXPECT_GE(zero.values.back(), 0.0);
  const auto five = axisTicks(5, 5);
  EXPECT_GE(five.values.size(), 4u);
  EXPECT_LE(five.values.front(), 5.0);
  EXPECT_GE(five.values.back(), 5.0);
}

// The default run's plots: APS saturation over the run (0.25 ms to 1.5 s, 0-100 %) stacked over the
// centre error of its windows (0.1-1.4 s, errors up to 3.4 px): four labelled ticks on every axis.
TEST(AxisTicks, TheDefaultRunsPlotsHaveFourLabelledTicksOnEveryAxis) {
  using leo::sim::PlotPanel;
  using leo::sim::PlotSeries;
  PlotPanel error{"centre error per event window", "error (px)", {}, 0.0, -1.0};
  error.series.push_back({"centre", cv::Scalar(0, 0, 0), PlotSeries::Style::kDots, {{0.12, 1.1}, {0.7, 3.41}, {1.41, 0.6}}});
  PlotPanel saturation{"APS saturated pixels per frame", "saturated pixels (%)", {}, 0.0, 100.0};
  saturation.series.push_back({"mock-up", cv::Scalar(0, 0, 0), PlotSeries::Style::kLine, {{0.00025, 12.0}, {1.5, 80.0}}});
  const auto axes = leo::sim::plotAxes({error, saturation});
  EXPECT_GE(axes.x.labels.size(), 4u);
  ASSERT_EQ(axes.y.size(), 2u);
  for (const auto& y : axes.y) EXPECT_GE(y.labels.size(), 4u);
  for (const auto& label : axes.x.labels) EXPECT_FALSE(label.empty());
}

}  // namespace
