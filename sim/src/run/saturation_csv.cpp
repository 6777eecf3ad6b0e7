#include "leo/sim/run/saturation_csv.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "leo/core/atomic_file.h"
#include "leo/core/csv_row.h"
#include "leo/core/error.h"

namespace leo::sim {
namespace {
const char* const kHeader = "frame,t_start_s,t_end_s,saturated_percent,roi_saturated_percent,roi_pixels,ring_saturated_percent,ring_pixels";
// Files written before the ring's columns: read as rows whose ring is unknown.
const char* const kHeaderWithoutRing = "frame,t_start_s,t_end_s,saturated_percent,roi_saturated_percent,roi_pixels";

std::string optionalNumber(const std::optional<double>& v) { return v ? fmt::format("{:.17g}", *v) : std::string(); }
}  // namespace

std::optional<SaturationSummary> summariseSaturation(const std::vector<SaturationRow>& rows, std::optional<double> SaturationRow::*column) {
  SaturationSummary s;
  for (const SaturationRow& r : rows) {
    const std::optional<double>& v = r.*column;
    if (!v) continue;
    s.mean_percent += *v, s.max_percent = std::max(s.max_percent, *v), ++s.frames;
  }
  if (s.frames == 0) return std::nullopt;
  s.mean_percent /= static_cast<double>(s.frames);
  return s;
}

void writeSaturationCsv(const std::filesystem::path& path, const std::vector<SaturationRow>& rows) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << kHeader << '\n';
    for (const auto& r : rows)
      out << fmt::format("{},{:.17g},{:.17g},{:.17g},{},{},{},{}\n", r.frame, r.t_start_s, r.t_end_s, r.saturated_percent,
                         optionalNumber(r.roi_saturated_percent), r.roi_pixels, optionalNumber(r.ring_saturated_percent), r.ring_pixels);
  });
}

std::vector<SaturationRow> readSaturationCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open saturation file");
  std::string line;
  if (!std::getline(in, line) || (line != kHeader && line != kHeaderWithoutRing))
    throw InputError(fmt::format("{}:1: expected the header '{}'", path.string(), kHeader));
  const std::size_t columns = line == kHeader ? 8 : 6;
  std::vector<SaturationRow> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    // The RoI and ring columns are empty when the mock-up or the ring is out of view: parsed apart
    // from the others.
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
    if (line.back() == ',') fields.emplace_back();
    if (fields.size() != columns)
      throw InputError(fmt::format("{}:{}: expected {} columns ({}), got {}", path.string(), n, columns,
                                   columns == 8 ? kHeader : kHeaderWithoutRing, fields.size()));
    const bool has_roi = !fields[4].empty(), has_ring = columns == 8 && !fields[6].empty();
    if (!has_roi) fields[4] = "0";
    if (columns == 8 && !has_ring) fields[6] = "0";
    std::string joined = fields[0];
    for (size_t k = 1; k < columns; ++k) joined += "," + fields[k];
    const std::vector<double> v = parseNumericCsvRow(path.string(), n, joined, static_cast<int>(columns));
    SaturationRow r;
    r.frame = static_cast<std::uint64_t>(v[0]);
    r.t_start_s = v[1], r.t_end_s = v[2], r.saturated_percent = v[3];
    if (has_roi) r.roi_saturated_percent = v[4];
    r.roi_pixels = static_cast<std::uint64_t>(v[5]);
    if (has_ring) r.ring_saturated_percent = v[6];
    if (columns == 8) r.ring_pixels = static_cast<std::uint64_t>(v[7]);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace leo::sim
