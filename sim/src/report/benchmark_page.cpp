// The page of a detection benchmark: per-scenario rates and errors, and the pooled error
// distributions over every scored window.
#include <fmt/format.h>

#include <algorithm>
#include <fstream>

#include "leo/core/error.h"
#include "leo/sim/report/csv_table.h"
#include "leo/sim/report/html_report.h"
#include "leo/sim/report/report.h"
#include "leo/sim/truth/evaluation.h"
#include "table_section.h"

namespace leo::sim {
namespace fs = std::filesystem;
namespace {

std::vector<WindowScore> pooledWindows(const fs::path& scores) {
  std::vector<WindowScore> windows;
  if (!fs::is_directory(scores)) return windows;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(scores))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    const nlohmann::json j = readJsonFile(f);
    if (j.contains("windows"))
      for (const auto& w : j.at("windows")) windows.push_back(windowScoreFromJson(w));
  }
  return windows;
}

// The error distribution as the share of true positives at or under each error (an ECDF).
ReportSeries distribution(const std::string& label, std::vector<double> errors) {
  std::sort(errors.begin(), errors.end());
  ReportSeries s{label};
  for (size_t k = 0; k < errors.size(); ++k)
    s.x.push_back(errors[k]), s.y.emplace_back(static_cast<double>(k + 1) / static_cast<double>(errors.size()));
  return s;
}

void distributionChart(HtmlReport& page, const std::string& id, const std::string& title, const std::string& x_label,
                       const std::vector<ReportSeries>& series) {
  ReportChart c{id, title};
  c.kind = "line", c.x_label = x_label, c.y_label = "share of true positives at or under";
  for (const auto& s : series)
    if (!s.x.empty()) c.series.push_back(s);  // roll needs the markers: a run may have none
  page.chart(std::move(c));
}

}  // namespace

void writeBenchmarkPage(const fs::path& dir, const fs::path& out) {
  const CsvTable t = readCsvTable(dir / "benchmark.csv");
  HtmlReport page("leosim detection benchmark: " + dir.filename().string(),
                  fmt::format("{} scenarios and the pooled row, from benchmark.csv; the pooled windows from scores/.", t.rows.size() - 1));
  page.heading("Per scenario");
  ReportChart rate{"benchmark-rate", "Ring found, of the windows with it in view"};
  rate.kind = "bar", rate.x_label = "scenario", rate.y_label = "share", rate.csv = "benchmark.csv", rate.csv_skip = "pooled";
  ReportChart error{"benchmark-error", "Centre error, mean and max"};
  error.kind = "bar", error.x_label = "scenario", error.y_label = "px", error.csv = "benchmark.csv", error.csv_skip = "pooled";
  ReportSeries found{"found"}, mean{"mean"}, max{"max"};
  for (size_t r = 0; r < t.rows.size(); ++r) {
    if (t.cell(r, "scenario") == "pooled") continue;
    rate.x_categories.push_back(t.cell(r, "scenario"));
    for (ReportSeries* s : {&found, &mean, &max}) s->x.push_back(static_cast<double>(found.y.size()));
    found.y.push_back(t.numeric(r, "detection_rate"));
    mean.y.push_back(t.numeric(r, "centre_error_mean_px"));
    max.y.push_back(t.numeric(r, "centre_error_max_px"));
  }
  error.x_categories = rate.x_categories;
  rate.series = {found};
  error.series = {mean, max};
  page.chart(std::move(rate));
  page.chart(std::move(error));
  csvAsTable(page, t);
  const std::vector<WindowScore> windows = pooledWindows(dir / "scores");
  std::vector<double> centre, position, normal, roll;
  for (const auto& w : windows) {
    if (!w.true_positive) continue;
    if (w.centre_error_px >= 0) centre.push_back(w.centre_error_px);
    if (w.position_error_m >= 0) position.push_back(100.0 * w.position_error_m);
    if (w.normal_error_deg >= 0) normal.push_back(w.normal_error_deg);
    if (w.roll_error_deg >= 0) roll.push_back(w.roll_error_deg);
  }
  page.heading("Pooled error distributions");
  if (centre.empty()) {
    page.paragraph("No true positive among the scored windows: no error to show.");
  } else {
    page.paragraph(fmt::format("{} scored windows, {} true positives.", windows.size(), centre.size()));
    distributionChart(page, "benchmark-centre", "Centre error", "error (px)", {distribution("centre (px)", centre)});
    distributionChart(page, "benchmark-pose", "Pose error", "error (cm, deg)",
                      {distribution("position (cm)", position), distribution("normal (deg)", normal), distribution("roll (deg)", roll)});
  }
  page.write(out);
}

}  // namespace leo::sim
