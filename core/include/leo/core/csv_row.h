#pragma once
// One row of a numeric CSV file, with errors that name file:line and the column.
#include <string>
#include <vector>

namespace leo {

// Throws InputError "file:line: column k: expected a number, got 'x'" or "...: expected N columns, got M".
std::vector<double> parseNumericCsvRow(const std::string& file, int line_no, const std::string& line, std::size_t expected_columns);

}  // namespace leo
