#include "leo/sim/evaluation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "leo/core/error.h"
#include "leo/core/time.h"

namespace leo::sim {

nlohmann::json ErrorStats::json() const {
  if (count == 0) return {{"count", 0}, {"mean", nullptr}, {"median", nullptr}, {"p95", nullptr}, {"max", nullptr}};
  return {{"count", count}, {"mean", mean}, {"median", median}, {"p95", p95}, {"max", max}};
}

ErrorStats errorStats(std::vector<double> v) {
  ErrorStats s;
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  auto quantile = [&](double q) {
    const double pos = q * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<size_t>(std::floor(pos));
    const size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  s.median = quantile(0.5);
  s.p95 = quantile(0.95);
  s.max = v.back();
  return s;
}

double windowMidS(const detect::EventWindow& w) { return 0.5 * nsToSeconds(w.t_start_ns + w.t_end_ns); }

const LabelRow& nearestLabel(const std::vector<LabelRow>& labels, double t_s) {
  if (labels.empty()) throw InputError("labels: no ground-truth rows to evaluate against");
  return *std::min_element(labels.begin(), labels.end(),
                           [&](const LabelRow& a, const LabelRow& b) { return std::abs(a.t_s - t_s) < std::abs(b.t_s - t_s); });
}

Evaluation evaluateDetections(const std::vector<detect::WindowDetection>& detections, const std::vector<LabelRow>& labels) {
  if (labels.empty()) throw InputError("labels: no ground-truth rows to evaluate against");
  Evaluation ev;
  std::vector<double> centre, ellipse_centre, position, normal;
  for (const auto& d : detections) {
    const double t_mid = windowMidS(d.window);
    const RingTruth& g = nearestLabel(labels, t_mid).truth;
    WindowScore s;
    s.t_mid_s = t_mid;
    s.visible = g.visible;
    s.found = d.found;
    if (g.visible) {
      ++ev.visible;
      if (d.found) {
        ++ev.detected_visible;
        s.centre_error_px = (d.pose.centre_px - g.centre_px).norm();
        s.ellipse_centre_error_px = (d.ellipse.centre_px - g.ellipse.centre_px).norm();
        s.position_error_m = (d.pose.centre_cam - g.cam_from_ring.translation()).norm();
        const Eigen::Vector3d n_true = g.cam_from_ring.linear().col(2);
        s.normal_error_deg = std::acos(std::clamp(d.pose.normal_cam.dot(n_true), -1.0, 1.0)) * 180.0 / M_PI;
        centre.push_back(s.centre_error_px);
        ellipse_centre.push_back(s.ellipse_centre_error_px);
        position.push_back(s.position_error_m);
        normal.push_back(s.normal_error_deg);
      }
    } else {
      ++ev.not_visible;
      ev.false_positives += d.found ? 1 : 0;
    }
    ev.windows.push_back(s);
  }
  ev.centre_px = errorStats(centre);
  ev.ellipse_centre_px = errorStats(ellipse_centre);
  ev.position_m = errorStats(position);
  ev.normal_deg = errorStats(normal);
  return ev;
}

nlohmann::json Evaluation::json() const {
  return {{"windows", windows.size()},
          {"visible_windows", visible},
          {"rate_visible", visible ? nlohmann::json(detectionRate()) : nlohmann::json(nullptr)},
          {"false_positive_rate", not_visible ? nlohmann::json(falsePositiveRate()) : nlohmann::json(nullptr)},
          {"centre_error_px", centre_px.json()},
          {"ellipse_centre_error_px", ellipse_centre_px.json()},
          {"position_error_m", position_m.json()},
          {"normal_error_deg", normal_deg.json()}};
}

PlotPanel centreErrorPanel(const Evaluation& ev) {
  PlotPanel p{"centre error per event window", "px", {}, 0.0, -1.0};
  PlotSeries ring{"projected ring centre", cv::Scalar(200, 80, 0), PlotSeries::Style::kDots, {}};
  PlotSeries ellipse{"ellipse centre", cv::Scalar(0, 140, 255), PlotSeries::Style::kDots, {}};
  PlotSeries missed{"missed (ring visible)", cv::Scalar(0, 0, 220), PlotSeries::Style::kCrosses, {}};
  for (const auto& w : ev.windows) {
    if (w.visible && !w.found) missed.points.emplace_back(w.t_mid_s, 0.0);
    if (w.centre_error_px >= 0) ring.points.emplace_back(w.t_mid_s, w.centre_error_px);
    if (w.ellipse_centre_error_px >= 0) ellipse.points.emplace_back(w.t_mid_s, w.ellipse_centre_error_px);
  }
  p.series = {ring, ellipse, missed};
  return p;
}

void plotCentreErrors(const std::filesystem::path& png, const Evaluation& ev) { writeTimeSeriesPlot(png, {centreErrorPanel(ev)}); }

}  // namespace leo::sim
