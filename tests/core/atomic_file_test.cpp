#include "leo/core/atomic_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>
#include <stdexcept>
#include <thread>

#include "leo/core/error.h"
#include "temp_dir.h"

namespace leo {
namespace {
namespace fs = std::filesystem;
using leo::testing::readFile;
using leo::testing::TempDir;

TEST(AtomicFile, WritesAndReplaces) {
  TempDir dir;
  const fs::path p = dir.path() / "sub" / "a.txt";
  writeFileAtomically(p, "first");
  EXPECT_EQ(readFile(p), "first");
  writeFileAtomically(p, "second, longer");
  EXPECT_EQ(readFile(p), "second, longer");
  EXPECT_FALSE(fs::exists(temporaryPathFor(p)));
}

TEST(AtomicFile, ExceptionInWriterKeepsOldContentsAndRemovesTemporary) {
  TempDir dir;
  const fs::path p = dir.path() / "a.txt";
  writeFileAtomically(p, "old");
  EXPECT_THROW(writeFileAtomically(p,
                                   [](std::ostream& out) {
                                     out << "half";
                                     throw std::runtime_error("writer failed");
                                   }),
               std::runtime_error);
  EXPECT_EQ(readFile(p), "old");
  EXPECT_FALSE(fs::exists(temporaryPathFor(p)));
}

TEST(AtomicFile, ProcessKilledMidWriteLeavesNoPartialFile) {
  TempDir dir;
  const fs::path p = dir.path() / "data.bin";
  writeFileAtomically(p, "complete old contents");
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    writeFileAtomically(p, [&](std::ostream& out) {
      out << std::string(1 << 20, 'x');
      out.flush();
      const char ready = 'r';
      (void)!::write(pipe_fds[1], &ready, 1);  // tell the parent we are mid-write
      for (;;) ::pause();                      // and wait to be killed
    });
    ::_exit(0);
  }
  char ready = 0;
  ASSERT_EQ(::read(pipe_fds[0], &ready, 1), 1);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(readFile(p), "complete old contents");
  // The half-written temporary is hidden and pid-tagged; it never carries the target's name.
  for (const auto& e : fs::directory_iterator(dir.path())) {
    if (e.path() != p) {
      EXPECT_EQ(e.path().filename().string().rfind(".data.bin.tmp-", 0), 0u) << e.path();
    }
  }
  // The process that resumes (a new one: a folder is cleared once per process) clears the dead
  // writer's temporary with its first write there, but not a live one's (the parent of this test
  // process stands in for a writer still at work).
  const fs::path live = dir.path() / (".data.bin.tmp-" + std::to_string(::getppid()));
  writeFileAtomically(live, "another writer's half");
  const pid_t resumer = ::fork();
  ASSERT_GE(resumer, 0);
  if (resumer == 0) {
    writeFileAtomically(dir.path() / "other.txt", "new contents");
    ::_exit(0);
  }
  ::waitpid(resumer, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(readFile(dir.path() / "other.txt"), "new contents");
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir.path())) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{live.filename().string(), "data.bin", "other.txt"}));
  ::close(pipe_fds[0]);
  ::close(pipe_fds[1]);
}

TEST(AtomicFile, UnwritableDirectoryIsAnInputError) {
  TempDir dir;
  const fs::path blocker = dir.write("file", "x");
  try {
    writeFileAtomically(blocker / "inside.txt", "y");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create directory"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace leo
