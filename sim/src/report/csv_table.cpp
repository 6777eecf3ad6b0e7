#include "leo/sim/report/csv_table.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>

#include "leo/core/error.h"

namespace leo::sim {
namespace {

std::vector<std::string> splitQuoted(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"', ++i;
      } else {
        quoted = !quoted;
      }
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else if (c != '\r') {
      cells.back() += c;
    }
  }
  return cells;
}

}  // namespace

std::size_t CsvTable::column(const std::string& name) const {
  for (size_t k = 0; k < header.size(); ++k)
    if (header[k] == name) return k;
  throw InputError(fmt::format("{}: no column '{}' (a file of another leosim version?)", file.string(), name));
}

bool CsvTable::has(const std::string& name) const {
  for (const auto& h : header)
    if (h == name) return true;
  return false;
}

const std::string& CsvTable::cell(std::size_t row, const std::string& name) const { return rows.at(row).at(column(name)); }

std::optional<double> CsvTable::numeric(std::size_t row, const std::string& name) const {
  const std::string& text = cell(row, name);
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

CsvTable readCsvTable(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open");
  CsvTable t;
  t.file = file;
  std::string line;
  if (!std::getline(in, line)) throw InputError(file.string() + ": empty, expected a header line");
  t.header = splitQuoted(line);
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (line.empty()) continue;
    auto cells = splitQuoted(line);
    if (cells.size() != t.header.size())
      throw InputError(
          fmt::format("{}:{}: expected {} columns as the header has, got {}", file.string(), line_no, t.header.size(), cells.size()));
    t.rows.push_back(std::move(cells));
  }
  return t;
}

nlohmann::json readJsonFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": not a JSON document (" + e.what() + ")");
  }
}

}  // namespace leo::sim
