#pragma once
// One self-contained HTML page: headings, tables, Chart.js charts, an image gallery and the
// event-frame viewer, with Chart.js and leosim's page script inlined, so that a report opened from
// disk works offline and fetches nothing. The charts' data travel as JSON in the page; the script
// (sim/src/report/report.js) draws them and writes what it drew into #leosim-status for the
// browser test (tests/report/).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace leo::sim {

struct ReportSeries {
  explicit ReportSeries(std::string label_) : label(std::move(label_)) {}
  std::string label;
  std::vector<double> x;
  std::vector<std::optional<double>> y;      // null: a gap (a window without a value)
  std::vector<std::optional<double>> value;  // heat maps: the cell's value at (x, y)
  std::string colour;                        // CSS; empty: the page's palette
};

struct ReportChart {
  ReportChart(std::string id_, std::string title_) : id(std::move(id_)), title(std::move(title_)) {}
  std::string id, title;
  std::string kind = "line";  // line, scatter, bar (x_categories), heat (value per (x, y) cell)
  std::string x_label, y_label;
  std::string x_type = "linear", y_type = "linear";     // or "logarithmic"
  std::vector<std::string> x_categories, y_categories;  // bar: the bars; heat: y rows at 0, 1, ...
  // The CSV in the folder whose rows the chart plots, one point per row in every series (rows whose
  // first column is csv_skip left out), so a test can count them; empty for derived charts.
  std::string csv, csv_skip;
  double value_min = 0.0, value_max = 1.0;
  std::string value_unit;
  int cell_radius_px = 12;
  std::vector<ReportSeries> series;
};

struct GalleryImage {
  std::string data_uri, caption;
};

class HtmlReport {
 public:
  HtmlReport(std::string title, std::string subtitle);
  void heading(const std::string& text);
  void paragraph(const std::string& text);
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
  void chart(ReportChart chart);
  void gallery(const std::vector<GalleryImage>& images);
  // The event-frame viewer: {scale, frames: [{t_start_s, t_end_s, count, events (data URI), aps
  // (index or -1), truth, found ([cx, cy, a, b, angle_deg] or null)}], aps: [data URI], aps_names}.
  void viewer(nlohmann::json viewer, int width_px, int height_px);
  std::string html() const;
  void write(const std::filesystem::path& file) const;  // atomically

 private:
  std::string title_, subtitle_, body_;
  nlohmann::json charts_ = nlohmann::json::array();
  nlohmann::json viewer_;
};

std::string htmlEscaped(const std::string& text);
// "1.23" etc.: a number for a table cell, "–" for none.
std::string reportCell(std::optional<double> value, int significant = 4);

}  // namespace leo::sim
