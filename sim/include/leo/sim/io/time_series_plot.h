#pragma once
// Small PNG plots of quantities over time (the run's Fig. 2 / Fig. 6 style figures), drawn with
// OpenCV so a run folder needs no plotting stack to be read. Panels share the time axis and are
// stacked top to bottom.
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace leo::sim {

struct PlotSeries {
  std::string name;
  cv::Scalar colour_bgr;
  enum class Style { kLine, kDots, kCrosses } style = Style::kLine;
  std::vector<cv::Point2d> points;  // (x, value); x is time in s unless the panel says otherwise
};

struct PlotPanel {
  std::string title, y_label;
  std::vector<PlotSeries> series;
  double y_min = 0.0;
  double y_max = -1.0;  // below y_min: fitted to the data
  std::string x_unit = "s";
};

void writeTimeSeriesPlot(const std::filesystem::path& png, const std::vector<PlotPanel>& panels);

}  // namespace leo::sim
