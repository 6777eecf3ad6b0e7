#include "leo/sim/report/html_report.h"

#include <fmt/format.h>

#include <cmath>

#include "leo/core/atomic_file.h"
#include "leo/core/build_info.h"

namespace leo::sim {

// Both are compiled in from files of the tree (cmake/embed_text.cmake): Chart.js as Debian's
// libjs-chart.js ships it, and the page script.
extern const char kChartJsSource[];
extern const char kReportJsSource[];

namespace {

constexpr const char* kStyle = R"css(
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1100px; color: #222; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; } h2 { font-size: 1.2em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
.subtitle { color: #555; margin-top: 0; }
table { border-collapse: collapse; font-size: 0.9em; margin: 0.5em 0; }
th, td { border: 1px solid #ccc; padding: 2px 8px; text-align: right; } th { background: #f0f0f0; }
td:first-child, th:first-child { text-align: left; }
canvas.chart { border: 1px solid #eee; margin: 0.5em 0; } .table-wrap { overflow-x: auto; }
.gallery { display: flex; flex-wrap: wrap; gap: 10px; } .gallery figure { margin: 0; font-size: 0.8em; }
.viewer { display: flex; gap: 12px; flex-wrap: wrap; } .viewer canvas { border: 1px solid #888; background: #000; }
#leosim-status { display: none; }
)css";

// JSON inside <script> must not close the element: "</" is written "<\/", the same string to JSON.
std::string scriptSafe(std::string json) {
  for (size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3)) json.replace(at, 2, "<\\/");
  return json;
}

nlohmann::json optionalJson(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json chartJson(const ReportChart& c) {
  nlohmann::json series = nlohmann::json::array();
  for (const auto& s : c.series) {
    nlohmann::json y = nlohmann::json::array(), value = nlohmann::json::array();
    for (const auto& v : s.y) y.push_back(optionalJson(v));
    for (const auto& v : s.value) value.push_back(optionalJson(v));
    series.push_back({{"label", s.label}, {"x", s.x}, {"y", y}, {"value", value}, {"colour", s.colour}});
  }
  return {{"id", c.id},
          {"title", c.title},
          {"kind", c.kind},
          {"x_label", c.x_label},
          {"y_label", c.y_label},
          {"x_type", c.x_type},
          {"y_type", c.y_type},
          {"x_categories", c.x_categories.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.x_categories)},
          {"y_categories", c.y_categories.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.y_categories)},
          {"csv", c.csv},
          {"csv_skip", c.csv_skip},
          {"value_min", c.value_min},
          {"value_max", c.value_max},
          {"value_unit", c.value_unit},
          {"cell_radius_px", c.cell_radius_px},
          {"series", series}};
}

}  // namespace

std::string htmlEscaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string reportCell(std::optional<double> value, int significant) {
  if (!value || !std::isfinite(*value)) return "–";
  return fmt::format("{:.{}g}", *value, significant);
}

HtmlReport::HtmlReport(std::string title, std::string subtitle) : title_(std::move(title)), subtitle_(std::move(subtitle)) {}

void HtmlReport::heading(const std::string& text) { body_ += "<h2>" + htmlEscaped(text) + "</h2>\n"; }

void HtmlReport::paragraph(const std::string& text) { body_ += "<p>" + htmlEscaped(text) + "</p>\n"; }

void HtmlReport::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  body_ += "<div class=\"table-wrap\"><table><tr>";
  for (const auto& h : header) body_ += "<th>" + htmlEscaped(h) + "</th>";
  body_ += "</tr>\n";
  for (const auto& row : rows) {
    body_ += "<tr>";
    for (const auto& cell : row) body_ += "<td>" + htmlEscaped(cell) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</table></div>\n";
}

void HtmlReport::chart(ReportChart chart) {
  // A chart with nothing to draw says so in words: an empty frame would pass for a broken page.
  bool any = false;
  for (const auto& s : chart.series)
    for (size_t k = 0; k < s.x.size() && !any; ++k)
      any = chart.kind == "heat" ? k < s.value.size() && s.value[k].has_value() : k < s.y.size() && s.y[k].has_value();
  if (!any) {
    paragraph(chart.title + ": nothing to plot (no value in " + (chart.csv.empty() ? std::string("the folder") : chart.csv) + ").");
    return;
  }
  const int height = chart.kind == "heat" ? std::max(260, 60 + 34 * static_cast<int>(chart.y_categories.size())) : 320;
  body_ += fmt::format("<canvas class=\"chart\" id=\"{}\" width=\"1000\" height=\"{}\"></canvas>\n", htmlEscaped(chart.id), height);
  charts_.push_back(chartJson(chart));
}

void HtmlReport::gallery(const std::vector<GalleryImage>& images) {
  body_ += "<div class=\"gallery\">\n";
  for (const auto& g : images)
    body_ += "<figure><img src=\"" + g.data_uri + "\" alt=\"" + htmlEscaped(g.caption) + "\"><figcaption>" + htmlEscaped(g.caption) +
             "</figcaption></figure>\n";
  body_ += "</div>\n";
}

void HtmlReport::viewer(nlohmann::json viewer, int width_px, int height_px) {
  body_ += fmt::format(
      "<p><input type=\"range\" id=\"viewer-slider\" min=\"0\" max=\"0\" value=\"0\" style=\"width: 100%\"> <span id=\"viewer-time\"></span></p>\n"
      "<div class=\"viewer\"><canvas id=\"viewer-events\" width=\"{0}\" height=\"{1}\"></canvas>"
      "<canvas id=\"viewer-aps\" width=\"{0}\" height=\"{1}\"></canvas></div>\n"
      "<p>Left: the events of the frame (white ON, blue OFF), the true ring ellipse in red and the detected one in green. "
      "Right: the APS frame exposed at that time.</p>\n",
      width_px, height_px);
  viewer_ = std::move(viewer);
}

std::string HtmlReport::html() const {
  nlohmann::json data = {{"charts", charts_}};
  if (!viewer_.is_null()) data["viewer"] = viewer_;
  std::string page;
  page += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + htmlEscaped(title_) + "</title>\n";
  page += "<style>" + std::string(kStyle) + "</style>\n</head><body>\n";
  page += "<h1>" + htmlEscaped(title_) + "</h1>\n<p class=\"subtitle\">" + htmlEscaped(subtitle_) + "</p>\n";
  page += body_;
  page += "<p class=\"subtitle\">Written by " + htmlEscaped("leosim " + buildInfo().version + ", git " + buildInfo().git_hash) + ".</p>\n";
  page += "<pre id=\"leosim-status\">{}</pre>\n";
  page += "<script type=\"application/json\" id=\"leosim-data\">" + scriptSafe(data.dump()) + "</script>\n";
  page += "<script>" + std::string(kChartJsSource) + "</script>\n";
  page += "<script>" + std::string(kReportJsSource) + "</script>\n";
  page += "</body></html>\n";
  return page;
}

void HtmlReport::write(const std::filesystem::path& file) const { writeFileAtomically(file, html()); }

}  // namespace leo::sim
