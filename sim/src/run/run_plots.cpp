#include "leo/sim/run/run_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "leo/core/atomic_file.h"
#include "leo/core/time.h"
#include "leo/sim/io/time_series_plot.h"
#include "leo/core/angle.h"

namespace leo::sim {
namespace fs = std::filesystem;
namespace {

PlotPanel saturationPanel(const std::vector<SaturationRow>& rows) {
  PlotPanel p{"APS saturated pixels per frame", "saturated pixels (%)", {}, 0.0, 100.0};
  PlotSeries whole{"whole frame", cv::Scalar(120, 120, 120), PlotSeries::Style::kLine, {}};
  PlotSeries roi{"mock-up (RoI)", cv::Scalar(0, 90, 230), PlotSeries::Style::kLine, {}};
  for (const auto& r : rows) {
    const double t = 0.5 * (r.t_start_s + r.t_end_s);
    whole.points.emplace_back(t, r.saturated_percent);
    if (r.roi_saturated_percent) roi.points.emplace_back(t, *r.roi_saturated_percent);
  }
  p.series = {whole, roi};
  return p;
}

// Drawn at twice the sensor size (the animation is upscaled 2×).
void drawEllipse(cv::Mat& img, const detect::Ellipse& e, const cv::Scalar& colour) {
  if (!(e.semi_major_px > 0 && e.semi_minor_px > 0)) return;
  const cv::Point2f centre(static_cast<float>(2 * e.centre_px.x() + 0.5), static_cast<float>(2 * e.centre_px.y() + 0.5));
  const cv::Size2f axes(static_cast<float>(4 * e.semi_major_px), static_cast<float>(4 * e.semi_minor_px));
  cv::ellipse(img, cv::RotatedRect(centre, axes, static_cast<float>(degreesFromRadians(e.angle_rad))), colour, 1, cv::LINE_AA);
}

}  // namespace

void plotSaturation(const fs::path& png, const std::vector<SaturationRow>& rows) { writeTimeSeriesPlot(png, {saturationPanel(rows)}); }

void plotDetectionAndSaturation(const fs::path& png, const Evaluation* ev, const std::vector<SaturationRow>& rows) {
  std::vector<PlotPanel> panels;
  if (ev) panels.push_back(centreErrorPanel(*ev));
  PlotPanel sat = saturationPanel(rows);
  sat.title = "APS saturation of the mock-up (RoI) while the events are used for detection";
  sat.series.erase(sat.series.begin());  // the RoI only
  panels.push_back(sat);
  writeTimeSeriesPlot(png, panels);
}

bool writeEventAnimation(const fs::path& avi, const eventcam::EventStream& events, int width, int height,
                         const std::vector<detect::WindowDetection>* detections, const std::vector<LabelRow>& labels,
                         const AnimationOptions& o) {
  if (events.empty()) return false;
  const fs::path tmp = temporaryPathFor(avi);
  fs::create_directories(avi.parent_path());
  // OpenCV's built-in AVI/MJPEG writer needs the extension to pick the container.
  const fs::path tmp_avi = tmp.string() + ".avi";
  cv::VideoWriter video(tmp_avi.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), o.playback_fps, cv::Size(width * 2, height * 2));
  if (!video.isOpened()) return false;
  const std::int64_t step = secondsToNs(o.frame_interval_s);
  std::size_t i = 0, d = 0, l = 0;
  for (std::int64_t t = events.front().t_ns; i < events.size(); t += step) {
    cv::Mat frame(height, width, CV_8UC3, cv::Scalar(0, 0, 0));
    for (; i < events.size() && events[i].t_ns < t + step; ++i) {
      const auto& e = events[i];
      frame.at<cv::Vec3b>(e.y, e.x) = e.polarity > 0 ? cv::Vec3b(255, 255, 255) : cv::Vec3b(255, 120, 0);
    }
    cv::Mat big;
    cv::resize(frame, big, cv::Size(width * 2, height * 2), 0, 0, cv::INTER_NEAREST);
    const double t_mid_s = nsToSeconds(t + step / 2);
    while (l + 1 < labels.size() && labels[l + 1].t_s <= t_mid_s) ++l;
    if (!labels.empty() && labels[l].truth.ellipse_valid) drawEllipse(big, labels[l].truth.ellipse, cv::Scalar(0, 0, 255));
    if (detections) {
      while (d + 1 < detections->size() && static_cast<double>((*detections)[d + 1].window.t_start_ns) * kSecondsPerNs <= t_mid_s) ++d;
      if (!detections->empty()) {
        const auto& w = (*detections)[d];
        if (w.found && nsToSeconds(w.window.t_start_ns) <= t_mid_s) drawEllipse(big, w.ellipse, cv::Scalar(0, 220, 0));
      }
    }
    cv::putText(big, fmt::format("t = {:.3f} s", t_mid_s), {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(200, 200, 200));
    video.write(big);
  }
  video.release();
  fs::rename(tmp_avi, avi);
  return true;
}

}  // namespace leo::sim
