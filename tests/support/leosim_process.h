#pragma once
// The CLI as a user runs it, in a child process: started, killed, waited for; and two output
// folders compared file by file as a user would diff them, the fields that say how long and when a
// command ran left out.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "temp_dir.h"

extern char** environ;

namespace leo::testing {

// `leosim ARGS` with stdout and stderr into `log`, the environment this process has plus `env`
// ("NAME=value" each, e.g. a kill point of core/kill_point.h).
inline pid_t spawnLeosim(const std::vector<std::string>& args, const std::filesystem::path& log, const std::vector<std::string>& env = {}) {
  std::string exe = LEOSIM_CLI_PATH;
  std::vector<std::string> copy = args;
  std::vector<char*> argv{exe.data()};
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_copy = env;
  std::vector<char*> envp;
  for (char** e = environ; *e; ++e) envp.push_back(*e);
  for (auto& e : env_copy) envp.push_back(e.data());
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), envp.data()), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// The exit code, or minus the signal that ended it.
inline int waitExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

inline int runLeosim(const std::vector<std::string>& args, const std::filesystem::path& log, const std::vector<std::string>& env = {}) {
  return waitExit(spawnLeosim(args, log, env));
}

// A JSON file without the fields that say how long, when and by which command line it ran.
inline std::string jsonWithoutTimings(const std::filesystem::path& json_file) {
  nlohmann::json j = nlohmann::json::parse(readFile(json_file));
  for (const char* key : {"timing", "started_utc", "finished_utc", "command"}) j.erase(key);
  return j.dump(1);
}

// A CSV file without its timing column (a benchmark's latency), when it has one.
inline std::string csvWithoutTimingColumn(const std::string& csv) {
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
        if (cells[i].find("latency") != std::string::npos) drop = static_cast<int>(i);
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
      EXPECT_TRUE(csvWithoutTimingColumn(readFile(a / rel)) == csvWithoutTimingColumn(readFile(b / rel))) << rel << " differs";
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
