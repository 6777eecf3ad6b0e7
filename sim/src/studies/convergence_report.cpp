#include "leo/sim/studies/convergence_report.h"

#include <fmt/format.h>

#include "leo/core/atomic_file.h"
#include "leo/sim/time_series_plot.h"

namespace leo::sim {
namespace fs = std::filesystem;

namespace {

std::string csv(const std::vector<ConvergenceRow>& rows) {
  std::string s =
      "name,quality,reference,events,on_share,pixels_with_events,count_corr,count_corr_4x4,log_error_rms,log_error_p99,"
      "log_change_rms,log_change_p99,threshold,mean_spp,render_s,sensor_s,simulated_s,wall_s_per_simulated_s\n";
  for (const auto& r : rows)
    s += fmt::format("{},\"{}\",{},{},{:.6f},{},{:.6f},{:.6f},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.4f},{:.3f},{:.3f},{:.6g},{:.3f}\n", r.name, r.quality,
                     r.is_reference ? 1 : 0, r.events.events, r.events.onShare(), r.events.pixels_with_events, r.count_correlation,
                     r.count_correlation_4x4, r.log_error.rms, r.log_error.p99, r.log_error.change_rms, r.log_error.change_p99, r.threshold, r.mean_spp,
                     r.render_s, r.sensor_s, r.simulated_s, r.wallPerSimulated());
  return s;
}

std::string markdown(const std::vector<ConvergenceRow>& rows, const ConvergenceStudyOptions& o) {
  const ConvergenceRow& ref = rows.front();
  std::string s = fmt::format(
      "# Render convergence, {} s .. {} s at {} frames/s\n\n"
      "Each quality's frames go through the scenario's own lens and DVS (same seed); its events and its log sensor input "
      "ln(E + E_dark) are compared with the reference's, {} ({}). Log errors are in natural-log units, against a DVS "
      "threshold of {:.3g}; 'change' is the error's change from one frame to the next, which is what the DVS turns into "
      "events. The reference has noise of its own, about 1/√(its samples / a quality's) of that quality's.\n\n",
      o.start_s, o.end_s, o.rate_hz, ref.name, ref.quality, ref.threshold);
  s += "| quality | settings | events | vs ref. | ON share | pixels with events | count corr. | 4×4 corr. | log error RMS / p99 | change RMS / p99 | "
       "change p99 / threshold | mean spp | wall s per simulated s |\n";
  s += "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    const double ratio = ref.events.events ? static_cast<double>(r.events.events) / static_cast<double>(ref.events.events) - 1.0 : 0.0;
    s += fmt::format("| {}{} | {} | {} | {:+.1f} % | {:.3f} | {} | {:.3f} | {:.3f} | {:.3f} / {:.3f} | {:.3f} / {:.3f} | {:.2f} | {:.1f} | {:.1f} |\n", r.name,
                     r.is_reference ? " (reference)" : "", r.quality, r.events.events, 100.0 * ratio, r.events.onShare(), r.events.pixels_with_events,
                     r.count_correlation, r.count_correlation_4x4, r.log_error.rms, r.log_error.p99, r.log_error.change_rms, r.log_error.change_p99,
                     r.log_error.change_p99 / r.threshold, r.mean_spp, r.wallPerSimulated());
  }
  return s;
}

void plot(const fs::path& png, const std::vector<ConvergenceRow>& rows) {
  PlotSeries c1{"per-pixel count correlation", {60, 60, 220}, PlotSeries::Style::kDots, {}};
  PlotSeries c4{"4x4-block count correlation", {60, 160, 60}, PlotSeries::Style::kCrosses, {}};
  PlotSeries noise{"log change p99 / DVS threshold", {200, 80, 40}, PlotSeries::Style::kDots, {}};
  for (const auto& r : rows) {
    if (r.is_reference) continue;
    const double x = r.wallPerSimulated();
    c1.points.emplace_back(x, r.count_correlation);
    c4.points.emplace_back(x, r.count_correlation_4x4);
    noise.points.emplace_back(x, r.log_error.change_p99 / r.threshold);
  }
  std::vector<PlotPanel> panels{{"events against the reference", "correlation", {c1, c4}, 0.0, 1.0, "wall s / simulated s"},
                                {"noise in the sensor's input", "ratio", {noise}, 0.0, -1.0, "wall s / simulated s"}};
  writeTimeSeriesPlot(png, panels);
}

}  // namespace

void writeConvergenceReport(const fs::path& out, const std::vector<ConvergenceRow>& rows, const ConvergenceStudyOptions& o) {
  writeFileAtomically(out / "convergence.csv", csv(rows));
  writeFileAtomically(out / "convergence.md", markdown(rows, o));
  plot(out / "plots" / "convergence.png", rows);
}

}  // namespace leo::sim
