// The page of a lighting study: each metric as a heat map over the grid (sun azimuth across, one
// row per elevation × Earthshine × co-located setting), or as bars when the grid has no sun.
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "leo/sim/report/csv_table.h"
#include "leo/sim/report/html_report.h"
#include "leo/sim/report/report.h"
#include "table_section.h"

namespace leo::sim {
namespace fs = std::filesystem;
namespace {

struct Metric {
  const char* column;
  const char* title;
  const char* unit;
};
constexpr Metric kMetrics[] = {{"aps_roi_saturation_mean_percent", "APS mock-up (RoI) saturation, mean over the run", "%"},
                               {"event_rate_hz", "Event rate", "events/s"},
                               {"detection_rate_visible", "Ring found, of the windows with it in view", ""},
                               {"centre_error_mean_px", "Centre error, mean", "px"}};

std::string rowName(const CsvTable& t, std::size_t r) {
  return fmt::format("el {} · es {} · co {}", t.cell(r, "sun_elevation_deg").empty() ? "–" : t.cell(r, "sun_elevation_deg"),
                     t.cell(r, "earthshine_scale"), t.cell(r, "colocated") == "1" ? "on" : "off");
}

void heatMap(HtmlReport& page, const CsvTable& t, const Metric& m, std::size_t index) {
  std::vector<std::string> rows;
  std::map<std::string, int> row_of;
  ReportChart c{fmt::format("lighting-{}", index), std::string(m.title) + (m.unit[0] ? fmt::format(" ({})", m.unit) : "")};
  c.kind = "heat", c.x_label = "sun azimuth (deg)", c.y_label = "elevation · Earthshine · co-located";
  c.csv = "study.csv", c.value_unit = m.unit;
  ReportSeries cells{m.title};
  // Azimuths as columns, so that the cells fill the grid however unevenly the study spaced them.
  std::vector<double> azimuths;
  for (size_t r = 0; r < t.rows.size(); ++r) azimuths.push_back(t.numeric(r, "sun_azimuth_deg").value_or(0.0));
  std::sort(azimuths.begin(), azimuths.end());
  azimuths.erase(std::unique(azimuths.begin(), azimuths.end()), azimuths.end());
  for (const double a : azimuths) c.x_categories.push_back(fmt::format("{:g}", a));
  double lo = 1e300, hi = -1e300;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const std::string name = rowName(t, r);
    auto [it, added] = row_of.emplace(name, static_cast<int>(rows.size()));
    if (added) rows.push_back(name);
    const double azimuth = t.numeric(r, "sun_azimuth_deg").value_or(0.0);
    cells.x.push_back(static_cast<double>(std::lower_bound(azimuths.begin(), azimuths.end(), azimuth) - azimuths.begin()));
    cells.y.emplace_back(it->second);
    const auto v = t.numeric(r, m.column);
    cells.value.push_back(v);
    if (v) lo = std::min(lo, *v), hi = std::max(hi, *v);
  }
  c.y_categories = rows;
  c.cell_radius_px = std::clamp(380 / static_cast<int>(std::max<size_t>(1, azimuths.size())), 4, 16);
  c.value_min = lo <= hi ? lo : 0.0, c.value_max = lo <= hi ? hi : 1.0;
  c.series = {cells};
  page.chart(std::move(c));
  page.paragraph(fmt::format("{}: from {} (dark) to {} (bright); grey cells have no value.", m.title,
                             reportCell(lo <= hi ? std::optional(lo) : std::nullopt),
                             reportCell(lo <= hi ? std::optional(hi) : std::nullopt)));
}

void bars(HtmlReport& page, const CsvTable& t, const Metric& m, std::size_t index) {
  ReportChart c{fmt::format("lighting-{}", index), m.title};
  c.kind = "bar", c.x_label = "setting", c.y_label = m.unit, c.csv = "study.csv";
  ReportSeries s{m.title};
  for (size_t r = 0; r < t.rows.size(); ++r) {
    c.x_categories.push_back(t.cell(r, "setting"));
    s.x.push_back(static_cast<double>(r));
    s.y.push_back(t.numeric(r, m.column));
  }
  c.series = {s};
  page.chart(std::move(c));
}

}  // namespace

void writeLightingStudyPage(const fs::path& dir, const fs::path& out) {
  const CsvTable t = readCsvTable(dir / "study.csv");
  HtmlReport page("leosim lighting study: " + dir.filename().string(), fmt::format("{} settings, from study.csv.", t.rows.size()));
  bool grid = !t.rows.empty();
  for (size_t r = 0; r < t.rows.size(); ++r) grid = grid && t.numeric(r, "sun_azimuth_deg").has_value();
  size_t index = 0;
  for (const Metric& m : kMetrics) {
    bool any = false;
    for (size_t r = 0; r < t.rows.size(); ++r) any = any || t.numeric(r, m.column).has_value();
    if (!any) continue;
    page.heading(m.title);
    grid ? heatMap(page, t, m, index++) : bars(page, t, m, index++);
  }
  page.heading("The table");
  csvAsTable(page, t);
  page.write(out);
}

}  // namespace leo::sim
