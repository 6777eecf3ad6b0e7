// The page of a convergence study: how close each quality's events are to the reference's, against
// what it costs in samples per pixel.
#include <fmt/format.h>

#include "leo/sim/report/csv_table.h"
#include "leo/sim/report/html_report.h"
#include "leo/sim/report/report.h"
#include "table_section.h"

namespace leo::sim {
namespace fs = std::filesystem;

void writeConvergencePage(const fs::path& dir, const fs::path& out) {
  const CsvTable t = readCsvTable(dir / "convergence.csv");
  HtmlReport page("leosim convergence study: " + dir.filename().string(),
                  fmt::format("{} qualities against the reference, from convergence.csv (convergence.md says the window).", t.rows.size()));
  page.heading("Events against the reference");
  ReportChart c{"convergence", "Per-pixel and 4 × 4-block event-count correlation with the reference"};
  c.kind = "scatter", c.x_label = "mean samples per pixel", c.y_label = "correlation", c.x_type = "logarithmic", c.csv = "convergence.csv";
  ReportSeries pixel{"per pixel"}, block{"4 × 4 blocks"}, block_10ms{"4 × 4 blocks, 10 ms"};
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const double spp = t.numeric(r, "mean_spp").value_or(1.0);
    for (ReportSeries* s : {&pixel, &block, &block_10ms}) s->x.push_back(spp);
    pixel.y.push_back(t.numeric(r, "count_corr"));
    block.y.push_back(t.numeric(r, "count_corr_4x4"));
    block_10ms.y.push_back(t.has("count_corr_4x4_10ms") ? t.numeric(r, "count_corr_4x4_10ms") : std::nullopt);
  }
  c.series = {pixel, block, block_10ms};
  page.chart(std::move(c));
  page.heading("The table");
  std::vector<std::vector<std::string>> rows;
  for (size_t r = 0; r < t.rows.size(); ++r)
    rows.push_back({t.cell(r, "name"), t.cell(r, "quality"), t.cell(r, "events"), reportCell(t.numeric(r, "on_share"), 3),
                    reportCell(t.numeric(r, "count_corr"), 3), reportCell(t.numeric(r, "count_corr_4x4"), 3), t.cell(r, "frames"),
                    reportCell(t.numeric(r, "mean_spp"), 3)});
  page.table({"name", "quality", "events", "ON share", "corr.", "corr. 4×4", "frames", "mean spp"}, rows);
  page.write(out);
}

}  // namespace leo::sim
