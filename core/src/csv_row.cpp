#include "leo/core/csv_row.h"

#include <fmt/format.h>

#include <cstdlib>
#include <sstream>

#include "leo/core/error.h"

namespace leo {

std::vector<double> parseNumericCsvRow(const std::string& file, int line_no, const std::string& line, std::size_t expected_columns) {
  std::vector<double> v;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) v.push_back(parseCsvNumber(file, line_no, v.size() + 1, cell));
  if (v.size() != expected_columns)
    throw InputError(fmt::format("{}:{}: expected {} columns, got {}", file, line_no, expected_columns, v.size()));
  return v;
}

double parseCsvNumber(const std::string& file, int line_no, std::size_t column, const std::string& cell) {
  char* end = nullptr;
  const double d = std::strtod(cell.c_str(), &end);
  if (cell.empty() || *end != '\0')
    throw InputError(fmt::format("{}:{}: column {}: expected a number, got '{}'", file, line_no, column, cell));
  return d;
}

std::vector<std::string> splitCsvRow(const std::string& line) {
  std::vector<std::string> cells(1);
  for (char c : line) {
    if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back().push_back(c);
    }
  }
  return cells;
}

}  // namespace leo
