// The page of a run folder: what a user opens first after `leosim run`.
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "leo/core/angle.h"
#include "leo/core/error.h"
#include "leo/core/time.h"
#include "leo/detect/detections_csv.h"
#include "leo/eventcam/io/event_files.h"
#include "leo/sim/report/csv_table.h"
#include "leo/sim/report/html_report.h"
#include "leo/sim/report/report.h"
#include "leo/sim/report/report_images.h"
#include "leo/sim/run/run_figures.h"
#include "leo/sim/run/saturation_csv.h"
#include "leo/sim/truth/evaluation.h"
#include "leo/sim/truth/labels_csv.h"

namespace leo::sim {
namespace fs = std::filesystem;
namespace {

// The viewer's frames, as the seed paper's event frames: 10 ms each. Past this many the viewer
// strides through the run, so that a long run's page stays a few megabytes.
constexpr double kFrameS = 0.01;
constexpr std::size_t kMaxViewerFrames = 600;

// The figures as the run's own summary reader gives them (run_figures.h), the ON share from the
// events, and the detection's from the page's own scoring of the windows.
void summaryTable(HtmlReport& page, const RunFigures& f, const eventcam::EventStream& events, const Evaluation* ev) {
  std::size_t on = 0;
  for (const auto& e : events) on += e.polarity > 0;
  const auto share = [](std::size_t part, std::size_t whole) {
    return whole ? std::optional<double>(static_cast<double>(part) / static_cast<double>(whole)) : std::nullopt;
  };
  std::vector<std::vector<std::string>> rows = {{"simulated (s)", reportCell(f.simulated_s)},
                                                {"events", std::to_string(f.events)},
                                                {"event rate (events/s)", reportCell(f.event_rate_hz)},
                                                {"ON share", reportCell(share(on, events.size()), 3)},
                                                {"noise share (leak, shot, hot)", reportCell(f.noise_fraction, 3)},
                                                {"rendered frames", std::to_string(f.frames)}};
  if (f.saturation) {
    rows.push_back({"APS frames", std::to_string(f.saturation->frames)});
    rows.push_back({"APS mock-up saturation, mean (%)", reportCell(f.saturation->roi_mean_percent, 3)});
    rows.push_back({"APS mock-up saturation, max (%)", reportCell(f.saturation->roi_max_percent, 3)});
  }
  if (ev) {
    const auto median = [](const ErrorStats& e, double scale = 1.0) {
      return e.count ? std::optional<double>(scale * e.median) : std::nullopt;
    };
    rows.push_back({"detection windows", std::to_string(ev->windows.size())});
    rows.push_back({"ring found (of windows with it visible)", reportCell(share(ev->true_positives, ev->visible), 3)});
    rows.push_back({"false rings (of windows without it)", reportCell(share(ev->false_positives_not_visible, ev->not_visible), 3)});
    rows.push_back({"centre error median (px)", reportCell(median(ev->centre_px), 3)});
    rows.push_back({"position error median (cm)", reportCell(median(ev->position_m, 100.0), 3)});
    rows.push_back({"normal error median (deg)", reportCell(median(ev->normal_deg), 3)});
    rows.push_back({"roll error median (deg)", reportCell(median(ev->roll_deg), 3)});
  }
  page.table({"", "value"}, rows);
}

void saturationChart(HtmlReport& page, const std::vector<SaturationRow>& rows) {
  ReportChart c{"saturation", "APS saturated pixels per frame"};
  c.x_label = "time (s)", c.y_label = "saturated pixels (%)", c.csv = "saturation.csv";
  ReportSeries whole{"whole frame"}, roi{"mock-up (RoI)"};
  for (const auto& r : rows) {
    const double t = 0.5 * (r.t_start_s + r.t_end_s);
    whole.x.push_back(t), whole.y.emplace_back(r.saturated_percent);
    roi.x.push_back(t), roi.y.push_back(r.roi_saturated_percent);
  }
  c.series = {whole, roi};
  page.chart(std::move(c));
}

std::optional<double> positive(double v, double scale = 1.0) { return v >= 0.0 ? std::optional<double>(v * scale) : std::nullopt; }

void errorCharts(HtmlReport& page, const Evaluation& ev) {
  ReportChart centre{"centre-error", "Centre error per window (true positives)"};
  centre.kind = "scatter", centre.x_label = "window mid time (s)", centre.y_label = "error (px)", centre.csv = "detections.csv";
  ReportSeries projected{"ring centre (3D centre projected)"}, ellipse{"ellipse centre"};
  ReportChart pose{"pose-error", "Pose error per window (true positives)"};
  pose.kind = "scatter", pose.x_label = "window mid time (s)", pose.y_label = "error (cm, deg)", pose.csv = "detections.csv";
  ReportSeries position{"position (cm)"}, normal{"normal (deg)"}, roll{"roll (deg)"};
  for (const auto& w : ev.windows) {
    for (ReportSeries* s : {&projected, &ellipse, &position, &normal, &roll}) s->x.push_back(w.t_mid_s);
    projected.y.push_back(positive(w.centre_error_px));
    ellipse.y.push_back(positive(w.ellipse_centre_error_px));
    position.y.push_back(positive(w.position_error_m, 100.0));
    normal.y.push_back(positive(w.normal_error_deg));
    roll.y.push_back(positive(w.roll_error_deg));
  }
  centre.series = {projected, ellipse};
  pose.series = {position, normal, roll};
  page.chart(std::move(centre));
  page.chart(std::move(pose));
}

nlohmann::json ellipseJson(const detect::Ellipse& e) {
  return {e.centre_px.x(), e.centre_px.y(), e.semi_major_px, e.semi_minor_px, degreesFromRadians(e.angle_rad)};
}

// The APS frames as 8-bit PNGs (16-bit files hold DN << (16 - bits): the top byte is the picture).
nlohmann::json apsImages(const fs::path& dir, const std::vector<SaturationRow>& rows, std::vector<int>& index_of_row,
                         nlohmann::json& names) {
  nlohmann::json images = nlohmann::json::array();
  for (const auto& r : rows) {
    const fs::path file = dir / "aps" / fmt::format("{:06d}.png", r.frame);
    const cv::Mat raw = fs::exists(file) ? cv::imread(file.string(), cv::IMREAD_UNCHANGED) : cv::Mat();
    if (raw.empty()) {
      index_of_row.push_back(-1);
      continue;
    }
    cv::Mat eight;
    raw.convertTo(eight, CV_8U, raw.depth() == CV_16U ? 1.0 / 256.0 : 1.0);
    index_of_row.push_back(static_cast<int>(images.size()));
    images.push_back(pngDataUri(eight));
    names.push_back(file.filename().string());
  }
  return images;
}

cv::Mat eventFrame(const eventcam::EventStream& events, std::size_t& i, std::int64_t t_end_ns, int width, int height, std::size_t& count) {
  cv::Mat frame(height, width, CV_8UC3, cv::Scalar(0, 0, 0));
  count = 0;
  for (; i < events.size() && events[i].t_ns < t_end_ns; ++i, ++count) {
    const auto& e = events[i];
    frame.at<cv::Vec3b>(e.y, e.x) = e.polarity > 0 ? cv::Vec3b(255, 255, 255) : cv::Vec3b(255, 120, 0);
  }
  return frame;
}

void eventViewer(HtmlReport& page, const fs::path& dir, const eventcam::EventStream& events, const eventcam::EventFileInfo& info,
                 const std::vector<LabelRow>& labels, const std::vector<detect::WindowDetection>& detections,
                 const std::vector<SaturationRow>& saturation) {
  if (events.empty()) {
    page.paragraph("The run has no events: no event frames to show.");
    return;
  }
  std::vector<int> aps_of_row;
  nlohmann::json aps_names = nlohmann::json::array();
  nlohmann::json viewer = {{"scale", 2}, {"frames", nlohmann::json::array()}};
  viewer["aps"] = apsImages(dir, saturation, aps_of_row, aps_names);
  viewer["aps_names"] = aps_names;
  const std::int64_t step_ns = secondsToNs(kFrameS), t0 = events.front().t_ns, t1 = events.back().t_ns + 1;
  const auto frames = static_cast<std::size_t>((t1 - t0 + step_ns - 1) / step_ns);
  const std::size_t stride = (frames + kMaxViewerFrames - 1) / kMaxViewerFrames;
  std::size_t i = 0, l = 0, d = 0, a = 0;
  for (std::size_t k = 0; k < frames; k += stride) {
    const std::int64_t start = t0 + static_cast<std::int64_t>(k) * step_ns, end = start + step_ns;
    while (i < events.size() && events[i].t_ns < start) ++i;
    std::size_t count = 0;
    const cv::Mat frame = eventFrame(events, i, end, info.width, info.height, count);
    const double mid_s = nsToSeconds(start + step_ns / 2);
    nlohmann::json f = {{"t_start_s", nsToSeconds(start)}, {"t_end_s", nsToSeconds(end)}, {"count", count}, {"events", pngDataUri(frame)}};
    while (l + 1 < labels.size() && labels[l + 1].t_s <= mid_s) ++l;
    f["truth"] = !labels.empty() && labels[l].truth.ellipse_valid ? ellipseJson(labels[l].truth.ellipse) : nlohmann::json(nullptr);
    while (d + 1 < detections.size() && nsToSeconds(detections[d + 1].window.t_start_ns) <= mid_s) ++d;
    const bool found = !detections.empty() && detections[d].found && nsToSeconds(detections[d].window.t_start_ns) <= mid_s &&
                       nsToSeconds(detections[d].window.t_end_ns) + kFrameS >= mid_s;
    f["found"] = found ? ellipseJson(detections[d].ellipse) : nlohmann::json(nullptr);
    // The APS frame whose exposure is nearest the frame's middle.
    while (a + 1 < saturation.size() && saturation[a + 1].t_start_s <= mid_s) ++a;
    f["aps"] = saturation.empty() ? -1 : aps_of_row[a];
    viewer["frames"].push_back(std::move(f));
  }
  if (stride > 1) page.paragraph(fmt::format("The run is long: the viewer shows every {}th 10 ms frame.", stride));
  page.viewer(std::move(viewer), 2 * info.width, 2 * info.height);
}

}  // namespace

void writeRunPage(const fs::path& dir, const fs::path& out) {
  const nlohmann::json summary = readJsonFile(dir / "summary.json");
  const RunFigures figures = runFigures(summary);
  const std::vector<LabelRow> labels = readLabelsCsv(dir / "labels.csv");
  const std::vector<SaturationRow> saturation =
      fs::exists(dir / "saturation.csv") ? readSaturationCsv(dir / "saturation.csv") : std::vector<SaturationRow>{};
  const bool detected = fs::exists(dir / "detections.csv");
  const std::vector<detect::WindowDetection> detections =
      detected ? detect::readDetectionsCsv(dir / "detections.csv") : std::vector<detect::WindowDetection>{};
  eventcam::EventFileInfo info;
  const eventcam::EventStream events = eventcam::readEvents(dir / "events.h5", &info);
  std::optional<Evaluation> ev;
  if (detected) {
    // Scored by the rule the run was scored by (summary.json says it as "ellipse IoU >= X").
    EvaluationOptions scoring;
    if (summary.contains("detection") && summary["detection"].is_object() && summary["detection"].contains("match")) {
      const std::string rule = summary["detection"]["match"].is_string() ? summary["detection"]["match"].get<std::string>() : "";
      if (const size_t at = rule.find(">= "); at != std::string::npos) scoring.min_ellipse_iou = std::atof(rule.c_str() + at + 3);
    }
    ev = evaluateDetections(detections, labels, scoring);
  }

  // Named by its scenario, not its folder: a run's files do not depend on where it was written.
  const std::string scenario =
      summary.contains("scenario") && summary["scenario"].is_string() ? summary["scenario"].get<std::string>() : "?";
  HtmlReport page("leosim run of scenario '" + scenario + "'",
                  fmt::format("{} events over {:.3g} s; the run folder's files are the data.", events.size(), figures.simulated_s));
  page.heading("Summary");
  summaryTable(page, figures, events, ev ? &*ev : nullptr);
  page.heading("APS saturation");
  if (saturation.empty())
    page.paragraph("The run has no APS frames (aps.enabled: false).");
  else
    saturationChart(page, saturation);
  page.heading("Detection against the ground truth");
  if (!ev) {
    page.paragraph("The run did not detect (its scenario names no detect.model).");
  } else {
    page.paragraph(fmt::format("{} windows, {} with the ring in view; found in {}, {} false rings. Errors over the true positives.",
                               ev->windows.size(), ev->visible, ev->true_positives,
                               ev->false_positives_visible + ev->false_positives_not_visible));
    if (!ev->windows.empty()) errorCharts(page, *ev);
  }
  page.heading("Event frames");
  eventViewer(page, dir, events, info, labels, detections, saturation);
  page.write(out);
}

}  // namespace leo::sim
