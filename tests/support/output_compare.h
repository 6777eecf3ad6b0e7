#pragma once
// Two output folders compared file by file as a user would diff them, the fields that say how long
// and when a command ran left out.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "temp_dir.h"

namespace leo::testing {

// A JSON file without the fields that say how long, when and by which command line it ran.
inline std::string jsonWithoutTimings(const std::filesystem::path& json_file) {
  nlohmann::json j = nlohmann::json::parse(readFile(json_file));
  for (const char* key : {"timing", "started_utc", "finished_utc", "command"}) j.erase(key);
  return j.dump(1);
}

// A CSV file without its first column whose name holds `column` (a benchmark's latency), when it
// has one.
inline std::string csvWithoutColumn(const std::string& csv, const std::string& column = "latency") {
  std::istringstream in(csv);
  std::string line, out;
  int drop = -1;
  for (bool header = true; std::getline(in, line); header = false) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (header)
      for (size_t i = 0; i < cells.size(); ++i)
        if (drop < 0 && cells[i].find(column) != std::string::npos) drop = static_cast<int>(i);
    for (size_t i = 0; i < cells.size(); ++i)
      if (static_cast<int>(i) != drop) out += cells[i] + ",";
    out += "\n";
  }
  return out;
}

// A Markdown report without the last cell of each table row: a benchmark's latency column.
inline std::string markdownWithoutLastColumn(const std::string& md) {
  std::istringstream in(md);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.size() > 2 && line.front() == '|' && line.back() == '|') line.erase(line.rfind('|', line.size() - 2) + 1);
    out += line + "\n";
  }
  return out;
}

// Every file under a equals b's, byte for byte, but the wall-clock fields: the timing keys of JSON
// files, latency columns, the `*_timing.csv` files, and the last column of benchmark.md. Returns
// the number of files compared.
inline int expectSameFiles(const std::filesystem::path& a, const std::filesystem::path& b) {
  namespace fs = std::filesystem;
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(a)) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), a);
    const std::string name = rel.filename().string();
    ++files;
    if (!fs::exists(b / rel)) {
      ADD_FAILURE() << rel << " only in " << a;
    } else if (rel.extension() == ".json") {
      EXPECT_EQ(jsonWithoutTimings(a / rel), jsonWithoutTimings(b / rel)) << rel;
    } else if (name.size() > 11 && name.substr(name.size() - 11) == "_timing.csv") {
      continue;
    } else if (rel.extension() == ".csv") {
      EXPECT_TRUE(csvWithoutColumn(readFile(a / rel)) == csvWithoutColumn(readFile(b / rel))) << rel << " differs";
    } else if (name == "benchmark.md") {
      EXPECT_EQ(markdownWithoutLastColumn(readFile(a / rel)), markdownWithoutLastColumn(readFile(b / rel))) << rel;
    } else {
      EXPECT_TRUE(readFile(a / rel) == readFile(b / rel)) << rel << " differs";
    }
  }
  for (const auto& entry : fs::recursive_directory_iterator(b)) {
    if (entry.is_regular_file()) {
      EXPECT_TRUE(fs::exists(a / fs::relative(entry.path(), b))) << entry.path() << " only in " << b;
    }
  }
  return files;
}

}  // namespace leo::testing
