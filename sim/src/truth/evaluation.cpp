#include "leo/sim/truth/evaluation.h"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "leo/core/error.h"
#include "leo/core/time.h"
#include "leo/detect/ellipse_overlap.h"
#include "leo/core/angle.h"
#include "leo/core/order_statistics.h"

namespace leo::sim {

nlohmann::json ErrorStats::json() const {
  if (count == 0) return {{"count", 0}, {"mean", nullptr}, {"median", nullptr}, {"p95", nullptr}, {"max", nullptr}};
  return {{"count", count}, {"mean", mean}, {"median", median}, {"p95", p95}, {"max", max}};
}

ErrorStats errorStats(std::vector<double> v) {
  ErrorStats s;
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());  // the mean summed in ascending order, as it always was
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  s.max = v.back();
  s.median = interpolatedQuantile(v, 0.5);
  s.p95 = interpolatedQuantile(v, 0.95);
  return s;
}

double windowMidS(const detect::EventWindow& w) { return 0.5 * nsToSeconds(w.t_start_ns + w.t_end_ns); }

const LabelRow& nearestLabel(const std::vector<LabelRow>& labels, double t_s) {
  if (labels.empty()) throw InputError("labels: no ground-truth rows to evaluate against");
  return *std::min_element(labels.begin(), labels.end(),
                           [&](const LabelRow& a, const LabelRow& b) { return std::abs(a.t_s - t_s) < std::abs(b.t_s - t_s); });
}

namespace {
// Between two unit vectors.
double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return degreesFromRadians(std::acos(std::clamp(a.dot(b), -1.0, 1.0)));
}

// A detected x axis laid into the true ring plane, against the true x axis, about the true normal,
// folded into (-symmetry/2, symmetry/2]; -1 without an axis.
double rollErrorDeg(const Eigen::Vector3d& x_cam, const Eigen::Isometry3d& cam_from_ring, double symmetry_deg) {
  if (!x_cam.allFinite()) return -1.0;
  const Eigen::Vector3d n_true = cam_from_ring.linear().col(2), x_true = cam_from_ring.linear().col(0);
  const Eigen::Vector3d x_det = x_cam - n_true * n_true.dot(x_cam);
  if (x_det.squaredNorm() <= 1e-12) return -1.0;
  const double angle = degreesFromRadians(std::atan2(x_true.cross(x_det).dot(n_true), x_true.dot(x_det)));
  return std::abs(std::remainder(angle, symmetry_deg));
}
}  // namespace

void EvaluationOptions::check() const {
  if (!(min_ellipse_iou > 0.0 && min_ellipse_iou <= 1.0))
    throw InputError(fmt::format("--min-ellipse-iou: expected a number in (0, 1], got {}", min_ellipse_iou));
  if (!(roll_symmetry_deg > 0.0 && roll_symmetry_deg <= 360.0))
    throw InputError(fmt::format("roll symmetry: expected an angle in (0, 360] degrees, got {}", roll_symmetry_deg));
}

Evaluation tallyWindows(std::vector<WindowScore> windows, const EvaluationOptions& options) {
  Evaluation ev;
  ev.options = options;
  std::vector<double> centre, ellipse_centre, position, normal, roll, tracked_position, tracked_normal, tracked_roll;
  for (const WindowScore& s : windows) {
    if (s.visible && s.tracked_position_error_m >= 0.0) {
      ++ev.tracked_visible;
      tracked_position.push_back(s.tracked_position_error_m);
      tracked_normal.push_back(s.tracked_normal_error_deg);
      if (s.tracked_roll_error_deg >= 0.0) tracked_roll.push_back(s.tracked_roll_error_deg);
    }
    if (s.visible) {
      ++ev.visible;
      ev.false_positives_visible += s.false_positive ? 1 : 0;
    } else {
      ++ev.not_visible;
      ev.false_positives_not_visible += s.false_positive ? 1 : 0;
    }
    if (!s.true_positive) continue;
    ++ev.true_positives;
    centre.push_back(s.centre_error_px);
    ellipse_centre.push_back(s.ellipse_centre_error_px);
    position.push_back(s.position_error_m);
    normal.push_back(s.normal_error_deg);
    if (s.roll_error_deg >= 0.0) roll.push_back(s.roll_error_deg);
  }
  ev.windows = std::move(windows);
  ev.centre_px = errorStats(centre);
  ev.ellipse_centre_px = errorStats(ellipse_centre);
  ev.position_m = errorStats(position);
  ev.normal_deg = errorStats(normal);
  ev.roll_deg = errorStats(roll);
  ev.tracked_position_m = errorStats(tracked_position);
  ev.tracked_normal_deg = errorStats(tracked_normal);
  ev.tracked_roll_deg = errorStats(tracked_roll);
  return ev;
}

nlohmann::json windowScoreJson(const WindowScore& w) {
  return {{"t_mid_s", w.t_mid_s},
          {"visible", w.visible},
          {"found", w.found},
          {"true_positive", w.true_positive},
          {"false_positive", w.false_positive},
          {"ellipse_iou", w.ellipse_iou},
          {"centre_error_px", w.centre_error_px},
          {"ellipse_centre_error_px", w.ellipse_centre_error_px},
          {"position_error_m", w.position_error_m},
          {"normal_error_deg", w.normal_error_deg},
          {"roll_error_deg", w.roll_error_deg},
          {"tracked_position_error_m", w.tracked_position_error_m},
          {"tracked_normal_error_deg", w.tracked_normal_error_deg},
          {"tracked_roll_error_deg", w.tracked_roll_error_deg}};
}

WindowScore windowScoreFromJson(const nlohmann::json& j) {
  WindowScore w;
  try {
    w.t_mid_s = j.at("t_mid_s").get<double>();
    w.visible = j.at("visible").get<bool>();
    w.found = j.at("found").get<bool>();
    w.true_positive = j.at("true_positive").get<bool>();
    w.false_positive = j.at("false_positive").get<bool>();
    w.ellipse_iou = j.at("ellipse_iou").get<double>();
    w.centre_error_px = j.at("centre_error_px").get<double>();
    w.ellipse_centre_error_px = j.at("ellipse_centre_error_px").get<double>();
    w.position_error_m = j.at("position_error_m").get<double>();
    w.normal_error_deg = j.at("normal_error_deg").get<double>();
    w.roll_error_deg = j.value("roll_error_deg", -1.0);
    w.tracked_position_error_m = j.value("tracked_position_error_m", -1.0);
    w.tracked_normal_error_deg = j.value("tracked_normal_error_deg", -1.0);
    w.tracked_roll_error_deg = j.value("tracked_roll_error_deg", -1.0);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("window score: ") + e.what());
  }
  return w;
}

Evaluation evaluateDetections(const std::vector<detect::WindowDetection>& detections, const std::vector<LabelRow>& labels,
                              const EvaluationOptions& options) {
  options.check();
  if (labels.empty()) throw InputError("labels: no ground-truth rows to evaluate against");
  std::vector<WindowScore> windows;
  for (const auto& d : detections) {
    const double t_mid = windowMidS(d.window);
    const RingTruth& g = nearestLabel(labels, t_mid).truth;
    WindowScore s;
    s.t_mid_s = t_mid;
    s.visible = g.visible;
    s.found = d.found;
    if (d.found && g.ellipse_valid) s.ellipse_iou = detect::ellipseIoU(d.ellipse, g.ellipse);
    s.true_positive = g.visible && d.found && s.ellipse_iou >= options.min_ellipse_iou;
    s.false_positive = d.found && !s.true_positive;
    if (s.true_positive) {
      s.centre_error_px = (d.pose.centre_px - g.centre_px).norm();
      s.ellipse_centre_error_px = (d.ellipse.centre_px - g.ellipse.centre_px).norm();
      s.position_error_m = (d.pose.centre_cam - g.cam_from_ring.translation()).norm();
      const Eigen::Vector3d n_true = g.cam_from_ring.linear().col(2);
      s.normal_error_deg = angleDeg(d.pose.normal_cam, n_true);
      s.roll_error_deg = rollErrorDeg(d.ring_x_cam, g.cam_from_ring, options.roll_symmetry_deg);
    }
    if (g.visible && d.tracked.valid) {
      s.tracked_position_error_m = (d.tracked.centre_cam - g.cam_from_ring.translation()).norm();
      s.tracked_normal_error_deg = angleDeg(d.tracked.normal_cam.normalized(), g.cam_from_ring.linear().col(2));
      s.tracked_roll_error_deg = rollErrorDeg(d.tracked.ring_x_cam, g.cam_from_ring, options.roll_symmetry_deg);
    }
    windows.push_back(s);
  }
  return tallyWindows(std::move(windows), options);
}

nlohmann::json Evaluation::json() const {
  return {{"windows", windows.size()},
          {"visible_windows", visible},
          {"not_visible_windows", not_visible},
          {"match", fmt::format("ellipse IoU >= {}", options.min_ellipse_iou)},
          {"true_positives", true_positives},
          {"misses", misses()},
          {"false_positives_visible", false_positives_visible},
          {"false_positives_not_visible", false_positives_not_visible},
          {"rate_visible", visible ? nlohmann::json(detectionRate()) : nlohmann::json(nullptr)},
          {"false_positive_rate", not_visible ? nlohmann::json(falsePositiveRate()) : nlohmann::json(nullptr)},
          {"centre_error_px", centre_px.json()},
          {"ellipse_centre_error_px", ellipse_centre_px.json()},
          {"position_error_m", position_m.json()},
          {"normal_error_deg", normal_deg.json()},
          {"roll_error_deg", roll_deg.json()},
          {"tracked_visible_windows", tracked_visible},
          {"tracked_position_error_m", tracked_position_m.json()},
          {"tracked_normal_error_deg", tracked_normal_deg.json()},
          {"tracked_roll_error_deg", tracked_roll_deg.json()}};
}

PlotPanel centreErrorPanel(const Evaluation& ev) {
  PlotPanel p{"centre error per event window", "error (px)", {}, 0.0, -1.0};
  PlotSeries ring{"projected ring centre", cv::Scalar(200, 80, 0), PlotSeries::Style::kDots, {}};
  PlotSeries ellipse{"ellipse centre", cv::Scalar(0, 140, 255), PlotSeries::Style::kDots, {}};
  PlotSeries missed{"missed (ring visible)", cv::Scalar(0, 0, 220), PlotSeries::Style::kCrosses, {}};
  PlotSeries wrong{"false positive (not the ring)", cv::Scalar(160, 0, 160), PlotSeries::Style::kCrosses, {}};
  for (const auto& w : ev.windows) {
    if (w.visible && !w.true_positive) missed.points.emplace_back(w.t_mid_s, 0.0);
    if (w.false_positive) wrong.points.emplace_back(w.t_mid_s, 0.0);
    if (w.centre_error_px >= 0) ring.points.emplace_back(w.t_mid_s, w.centre_error_px);
    if (w.ellipse_centre_error_px >= 0) ellipse.points.emplace_back(w.t_mid_s, w.ellipse_centre_error_px);
  }
  p.series = {ring, ellipse, missed, wrong};
  return p;
}

void plotCentreErrors(const std::filesystem::path& png, const Evaluation& ev) { writeTimeSeriesPlot(png, {centreErrorPanel(ev)}); }

}  // namespace leo::sim
