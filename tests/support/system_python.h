#pragma once
// Debian's Python (/usr/bin/python3), which has ROS's rosbag module; a pyenv or venv python first
// on PATH may not. A test runs a script of its own with it, for an implementation independent of
// leosim's.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "temp_dir.h"

namespace leo::testing {

// Runs `script` (written into dir) with `args`; returns what it printed, stdout and stderr, and
// fails the test when it exits non-zero.
inline std::string runSystemPython(const TempDir& dir, const std::string& script, const std::string& args) {
  const auto file = dir.write("script.py", script);
  std::string out;
  FILE* p = popen(("/usr/bin/python3 " + file.string() + " " + args + " 2>&1").c_str(), "r");
  char buffer[4096];
  while (p && fgets(buffer, sizeof buffer, p)) out += buffer;
  EXPECT_EQ(p ? pclose(p) : -1, 0) << out.substr(0, 2000);
  return out;
}

}  // namespace leo::testing
