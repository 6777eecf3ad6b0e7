#include "leo/sim/studies/convergence_report.h"

#include <fmt/format.h>

#include "leo/core/atomic_file.h"
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "leo/sim/io/png_file.h"

namespace leo::sim {
namespace fs = std::filesystem;

namespace {

std::string csv(const std::vector<ConvergenceRow>& rows) {
  std::string s =
      "name,quality,reference,events,on_share,pixels_with_events,count_corr,count_corr_4x4,log_error_rms,log_error_p99,"
      "log_change_rms,log_change_over_half_threshold,threshold,mean_spp,render_s,sensor_s,simulated_s,wall_s_per_simulated_s,"
      "room_events,room_count_corr,mockup_events,mockup_count_corr,port_events,port_count_corr,frames,log_error_measured,count_corr_4x4_10ms\n";
  for (const auto& r : rows) {
    s += fmt::format("{},\"{}\",{},{},{:.6f},{},{:.6f},{:.6f},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.4f},{:.3f},{:.3f},{:.6g},{:.3f}\n",
                     r.name, r.quality, r.is_reference ? 1 : 0, r.events.events, r.events.onShare(), r.events.pixels_with_events,
                     r.count_correlation, r.count_correlation_4x4, r.log_error.rms, r.log_error.p99, r.log_error.change_rms,
                     r.log_error.change_over_limit, r.threshold, r.mean_spp, r.render_s, r.sensor_s, r.simulated_s, r.wallPerSimulated());
    s.pop_back();
    for (const auto& g : r.regions) s += fmt::format(",{},{:.6f}", g.events, g.count_correlation);
    s += fmt::format(",{},{},{:.6f}\n", r.frames, r.log_error_measured ? 1 : 0, r.count_correlation_4x4_10ms);
  }
  return s;
}

std::string markdown(const std::vector<ConvergenceRow>& rows, const ConvergenceStudyOptions& o) {
  const ConvergenceRow& ref = rows.front();
  std::string s = fmt::format(
      "# Render convergence, {} s .. {} s at {} frames/s\n\n"
      "Each quality's frames go through the scenario's own lens and DVS (same seed); its events and its log sensor input "
      "ln(E + E_dark) are compared with the reference's, {} ({}). Log errors are in natural-log units, against a DVS "
      "threshold of {:.3g}; 'change' is the error's change from one frame to the next, which is what the DVS turns into "
      "events: its RMS, and the share of pixel-frames where it passes half a threshold. The reference has noise of its own, about 1/√(its samples / a quality's) of that quality's.\n\n",
      o.start_s, o.end_s, o.rate_hz, ref.name, ref.quality, ref.threshold);
  if (o.own_time_sampling)
    s += fmt::format(
        "Each quality rendered when its own time sampling said (as `leosim run` paces it, without APS exposures), the "
        "reference at {} frames/s; a quality's log errors need its frames at the reference's times, and are '–' where they are not.\n\n",
        o.rate_hz);
  s +=
      "| quality | settings | events | vs ref. | ON share | pixels with events | count corr. | 4×4 corr. | 4×4, 10 ms corr. | log error RMS / p99 | change RMS | "
      "change > ½ threshold | frames | mean spp | wall s per simulated s |\n";
  s += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    const double ratio = ref.events.events ? static_cast<double>(r.events.events) / static_cast<double>(ref.events.events) - 1.0 : 0.0;
    const std::string log_errors = r.log_error_measured ? fmt::format("{:.3f} / {:.3f} | {:.3f} | {:.2e}", r.log_error.rms, r.log_error.p99,
                                                                      r.log_error.change_rms, r.log_error.change_over_limit)
                                                        : std::string("– | – | –");
    s += fmt::format("| {}{} | {} | {} | {:+.1f} % | {:.3f} | {} | {:.3f} | {:.3f} | {:.3f} | {} | {} | {:.1f} | {:.1f} |\n", r.name,
                     r.is_reference ? " (reference)" : "", r.quality, r.events.events, 100.0 * ratio, r.events.onShare(),
                     r.events.pixels_with_events, r.count_correlation, r.count_correlation_4x4, r.count_correlation_4x4_10ms, log_errors,
                     r.frames, r.mean_spp, r.wallPerSimulated());
  }
  s +=
      "\nBy what the pixels see over the window (the port, the rest of the mock-up, the room): events against the reference's, "
      "and the per-pixel count correlation.\n\n| quality | room events | room corr. | mock-up events | mock-up corr. | port events | port corr. |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    s += "| " + r.name;
    for (size_t g = 0; g < r.regions.size(); ++g) {
      const double ref_events = static_cast<double>(ref.regions[g].events);
      const double ratio = ref_events > 0 ? static_cast<double>(r.regions[g].events) / ref_events - 1.0 : 0.0;
      s += fmt::format(" | {} ({:+.0f} %) | {:.3f}", r.regions[g].events, 100.0 * ratio, r.regions[g].count_correlation);
    }
    s += " |\n";
  }
  return s;
}

// A labelled scatter of each quality: what it costs (wall s per simulated s, log scale) against how
// close its events are to the reference's. The time-series helper has no point labels, and a
// quality is only readable here by its name.
void plot(const fs::path& png, const std::vector<ConvergenceRow>& rows) {
  constexpr int W = 820, H = 460, L = 64, R = 150, T = 40, B = 48;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Scalar black(0, 0, 0), grey(225, 225, 225), pixel_colour(200, 60, 60), block_colour(60, 150, 60);
  double x0 = 1e300, x1 = 0.0;
  for (const auto& r : rows)
    if (!r.is_reference && r.wallPerSimulated() > 0.0) x0 = std::min(x0, r.wallPerSimulated()), x1 = std::max(x1, r.wallPerSimulated());
  if (!(x1 > 0.0)) x0 = 1.0, x1 = 10.0;
  const double lx0 = std::log10(x0) - 0.1, lx1 = std::log10(std::max(x1, x0 * 1.01)) + 0.1;
  auto at = [&](double x, double corr) {
    constexpr double kLogAxisFloor = 1e-9;  // s per s: a zero cost drawn at the axis' left end, not at -inf
    const double fx = (std::log10(std::max(x, kLogAxisFloor)) - lx0) / (lx1 - lx0), fy = std::clamp(corr, 0.0, 1.0);
    return cv::Point(L + static_cast<int>(fx * (W - L - R)), H - B - static_cast<int>(fy * (H - T - B)));
  };
  cv::rectangle(img, {L, T}, {W - R, H - B}, black);
  cv::putText(img, "events against the reference: per-pixel (circles) and 4x4-block (crosses) count correlation", {L, 22},
              cv::FONT_HERSHEY_SIMPLEX, 0.42, black);
  for (int g = 0; g <= 10; ++g) {
    const cv::Point q = at(std::pow(10.0, lx0), g / 10.0);
    cv::line(img, {L, q.y}, {W - R, q.y}, grey);
    cv::putText(img, fmt::format("{:.1f}", g / 10.0), {L - 30, q.y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.38, black);
  }
  for (int e = static_cast<int>(std::ceil(lx0)); e <= static_cast<int>(std::floor(lx1)); ++e)
    for (int m : {1, 2, 5}) {
      const double x = m * std::pow(10.0, e);
      if (std::log10(x) < lx0 || std::log10(x) > lx1) continue;
      const cv::Point q = at(x, 0.0);
      cv::line(img, {q.x, T}, {q.x, H - B}, grey);
      cv::putText(img, fmt::format("{:g}", x), {q.x - 10, H - B + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.38, black);
    }
  cv::putText(img, "wall s per simulated s (log)", {L + (W - L - R) / 2 - 90, H - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.42, black);
  for (const auto& r : rows) {
    if (r.is_reference) continue;
    const cv::Point p1 = at(r.wallPerSimulated(), r.count_correlation), p4 = at(r.wallPerSimulated(), r.count_correlation_4x4);
    cv::circle(img, p1, 4, pixel_colour, cv::FILLED, cv::LINE_AA);
    cv::drawMarker(img, p4, block_colour, cv::MARKER_TILTED_CROSS, 9, 2);
    cv::putText(img, r.name, {p1.x + 7, p1.y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.36, black);
  }
  writePngAtomically(png, img);
}

}  // namespace

void writeConvergenceReport(const fs::path& out, const std::vector<ConvergenceRow>& rows, const ConvergenceStudyOptions& o) {
  writeFileAtomically(out / "convergence.csv", csv(rows));
  writeFileAtomically(out / "convergence.md", markdown(rows, o));
  plot(out / "plots" / "convergence.png", rows);
}

}  // namespace leo::sim
