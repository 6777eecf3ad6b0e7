#include "leo/sim/run/saturation_csv.h"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "leo/core/atomic_file.h"
#include "leo/core/csv_row.h"
#include "leo/core/error.h"

namespace leo::sim {
namespace {
const char* const kHeader = "frame,t_start_s,t_end_s,saturated_percent,roi_saturated_percent,roi_pixels";
}

void writeSaturationCsv(const std::filesystem::path& path, const std::vector<SaturationRow>& rows) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << kHeader << '\n';
    for (const auto& r : rows)
      out << fmt::format("{},{:.17g},{:.17g},{:.17g},{},{}\n", r.frame, r.t_start_s, r.t_end_s, r.saturated_percent,
                         r.roi_saturated_percent ? fmt::format("{:.17g}", *r.roi_saturated_percent) : std::string(), r.roi_pixels);
  });
}

std::vector<SaturationRow> readSaturationCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open saturation file");
  std::string line;
  if (!std::getline(in, line) || line != kHeader) throw InputError(fmt::format("{}:1: expected the header '{}'", path.string(), kHeader));
  std::vector<SaturationRow> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    // The RoI column is empty when the mock-up is out of view: parse it apart from the others.
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    if (fields.size() != 6)
      throw InputError(fmt::format("{}:{}: expected 6 columns ({}), got {}", path.string(), n, kHeader, fields.size()));
    const bool has_roi = !fields[4].empty();
    if (!has_roi) fields[4] = "0";
    std::string joined = fields[0];
    for (size_t k = 1; k < 6; ++k) joined += "," + fields[k];
    const std::vector<double> v = parseNumericCsvRow(path.string(), n, joined, 6);
    SaturationRow r;
    r.frame = static_cast<std::uint64_t>(v[0]);
    r.t_start_s = v[1], r.t_end_s = v[2], r.saturated_percent = v[3];
    if (has_roi) r.roi_saturated_percent = v[4];
    r.roi_pixels = static_cast<std::uint64_t>(v[5]);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace leo::sim
