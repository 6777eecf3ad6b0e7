#pragma once
// `leosim ARGS` run to completion in a shell, stdout and stderr together: what a user sees.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace leo::testing {

struct CliResult {
  int rc;
  std::string output;
};

inline CliResult runLeosim(const std::string& args) {
  const std::string cmd = std::string(LEOSIM_CLI_PATH) + " " + args + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  return {WEXITSTATUS(status), out};
}

}  // namespace leo::testing
