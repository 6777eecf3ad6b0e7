#pragma once
// The files leosim wrote, read for a report. A CSV whole: the header, and cells as text
// (double-quoted cells may hold commas, as convergence.csv's quality descriptions do); a JSON
// document.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace leo::sim {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // The column's index; InputError naming the file when it has none of that name.
  std::size_t column(const std::string& name) const;
  bool has(const std::string& name) const;
  const std::string& cell(std::size_t row, const std::string& name) const;
  std::optional<double> numeric(std::size_t row, const std::string& name) const;  // empty or not a number: none
  std::filesystem::path file;
};

CsvTable readCsvTable(const std::filesystem::path& file);        // InputError on a missing file or a ragged row
nlohmann::json readJsonFile(const std::filesystem::path& file);  // InputError naming the file when it is not JSON

}  // namespace leo::sim
