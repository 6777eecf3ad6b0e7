#pragma once
// Small PNG plots of quantities over time (the run's Fig. 2 / Fig. 6 style figures), drawn with
// OpenCV so a run folder needs no plotting stack to be read. Panels share the x axis and are
// stacked top to bottom; both axes have ticks at 1-2-5 steps (axis_ticks.h) and a title with the unit.
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "leo/sim/io/axis_ticks.h"

namespace leo::sim {

struct PlotSeries {
  std::string name;
  cv::Scalar colour_bgr;
  enum class Style { kLine, kDots, kCrosses } style = Style::kLine;
  std::vector<cv::Point2d> points;  // (x, value); x is time in s unless the panel says otherwise
};

struct PlotPanel {
  std::string title, y_label;  // y_label: the quantity and its unit, "error (px)"
  std::vector<PlotSeries> series;
  double y_min = 0.0;
  double y_max = -1.0;  // below y_min: fitted to the data
  std::string x_label = "time (s)";
};

// The axes a plot of these panels gets: the shared x range and ticks, and each panel's y range and ticks.
struct PlotAxes {
  double x_min = 0.0, x_max = 1.0;
  AxisTicks x;
  std::vector<std::pair<double, double>> y_range;
  std::vector<AxisTicks> y;
};
PlotAxes plotAxes(const std::vector<PlotPanel>& panels);

void writeTimeSeriesPlot(const std::filesystem::path& png, const std::vector<PlotPanel>& panels);

}  // namespace leo::sim
