#pragma once
// The CLI as a user runs it, in a child process: started, killed, waited for.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <string>
#include <vector>

#include "output_compare.h"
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

}  // namespace leo::testing
