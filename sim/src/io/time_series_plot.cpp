#include "leo/sim/io/time_series_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "leo/sim/io/axis_ticks.h"
#include "leo/sim/io/png_file.h"

namespace leo::sim {

PlotAxes plotAxes(const std::vector<PlotPanel>& panels) {
  PlotAxes axes;
  double t0 = 1e300, t1 = -1e300;
  for (const auto& p : panels)
    for (const auto& s : p.series)
      for (const auto& q : s.points) t0 = std::min(t0, q.x), t1 = std::max(t1, q.x);
  if (!(t1 > t0)) t0 = t0 > 1e299 ? 0.0 : t0, t1 = t0 + 1.0;
  axes.x_min = t0, axes.x_max = t1;
  axes.x = axisTicks(t0, t1);
  for (const PlotPanel& p : panels) {
    double y_min = p.y_min, y_max = p.y_max;
    if (y_max < y_min) {
      y_max = y_min;
      for (const auto& s : p.series)
        for (const auto& q : s.points) y_max = std::max(y_max, q.y * 1.1);
      if (!(y_max > y_min)) y_max = y_min + 1.0;  // a flat panel still gets an axis
    }
    axes.y_range.emplace_back(y_min, y_max);
    axes.y.push_back(axisTicks(y_min, y_max));
  }
  return axes;
}

void writeTimeSeriesPlot(const std::filesystem::path& png, const std::vector<PlotPanel>& panels) {
  constexpr int W = 760, panel_h = 300, L = 64, R = 20, T = 36, B = 48;
  const int H = panel_h * static_cast<int>(std::max<size_t>(1, panels.size()));
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const PlotAxes axes = plotAxes(panels);
  const double t0 = axes.x_min, t1 = axes.x_max;
  const AxisTicks& x_ticks = axes.x;
  const cv::Scalar black(0, 0, 0), grid(225, 225, 225);
  constexpr double kFont = 0.38;
  for (size_t k = 0; k < panels.size(); ++k) {
    const PlotPanel& p = panels[k];
    const int top = static_cast<int>(k) * panel_h;
    const auto [y_min, y_max] = axes.y_range[k];
    auto at = [&](double t, double v) {
      const double fy = std::clamp((v - y_min) / (y_max - y_min), 0.0, 1.0);
      return cv::Point(L + static_cast<int>((t - t0) / (t1 - t0) * (W - L - R)),
                       top + panel_h - B - static_cast<int>(fy * (panel_h - T - B)));
    };
    const AxisTicks& y_ticks = axes.y[k];
    for (size_t g = 0; g < y_ticks.values.size(); ++g) {
      const cv::Point q = at(t0, y_ticks.values[g]);
      cv::line(img, q, {W - R, q.y}, grid);
      cv::putText(img, y_ticks.labels[g], {6, q.y + 4}, cv::FONT_HERSHEY_SIMPLEX, kFont, black);
    }
    for (size_t g = 0; g < x_ticks.values.size(); ++g) {
      const cv::Point q = at(x_ticks.values[g], y_min);
      cv::line(img, {q.x, top + T}, q, grid);
      cv::line(img, q, {q.x, q.y + 4}, black);
      const int half = 3 * static_cast<int>(x_ticks.labels[g].size());
      cv::putText(img, x_ticks.labels[g], {q.x - half, q.y + 16}, cv::FONT_HERSHEY_SIMPLEX, kFont, black);
    }
    cv::rectangle(img, {L, top + T}, {W - R, top + panel_h - B}, black);
    cv::putText(img, p.title, {L, top + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.45, black);
    cv::putText(img, p.y_label, {4, top + T - 6}, cv::FONT_HERSHEY_SIMPLEX, kFont, black);
    cv::putText(img, p.x_label, {(L + W - R) / 2 - 3 * static_cast<int>(p.x_label.size()), top + panel_h - 10}, cv::FONT_HERSHEY_SIMPLEX,
                kFont, black);
    int legend_x = L + 6;
    for (const auto& s : p.series) {
      for (size_t i = 0; i < s.points.size(); ++i) {
        const cv::Point q = at(s.points[i].x, s.points[i].y);
        switch (s.style) {
          case PlotSeries::Style::kLine:
            if (i > 0) cv::line(img, at(s.points[i - 1].x, s.points[i - 1].y), q, s.colour_bgr, 2, cv::LINE_AA);
            break;
          case PlotSeries::Style::kDots: cv::circle(img, q, 3, s.colour_bgr, cv::FILLED, cv::LINE_AA); break;
          case PlotSeries::Style::kCrosses: cv::drawMarker(img, q, s.colour_bgr, cv::MARKER_TILTED_CROSS, 8); break;
        }
      }
      cv::rectangle(img, {legend_x, top + T + 8}, {legend_x + 10, top + T + 18}, s.colour_bgr, cv::FILLED);
      cv::putText(img, s.name, {legend_x + 14, top + T + 18}, cv::FONT_HERSHEY_SIMPLEX, kFont, black);
      legend_x += 24 + 7 * static_cast<int>(s.name.size());
    }
  }
  writePngAtomically(png, img);
}

}  // namespace leo::sim
