#pragma once
// One row of a numeric CSV file, with errors that name file:line and the column.
#include <string>
#include <vector>

namespace leo {

// Throws InputError "file:line: column k: expected a number, got 'x'" or "...: expected N columns, got M".
std::vector<double> parseNumericCsvRow(const std::string& file, int line_no, const std::string& line, std::size_t expected_columns);

// One cell as a number (the whole cell), or InputError "file:line: column k: expected a number, got 'x'".
double parseCsvNumber(const std::string& file, int line_no, std::size_t column, const std::string& cell);

// The cells of a row split at every comma, empty ones kept (also a trailing one).
std::vector<std::string> splitCsvRow(const std::string& line);

}  // namespace leo
