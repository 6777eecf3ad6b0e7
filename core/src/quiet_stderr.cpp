#include "leo/core/quiet_stderr.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <mutex>

namespace leo {
namespace {
std::mutex mutex;
int holders = 0;
int saved_fd = -1;
}  // namespace

QuietStderr::QuietStderr() {
  const std::lock_guard<std::mutex> lock(mutex);
  if (holders++ > 0) return;
  std::fflush(stderr);
  saved_fd = ::dup(2);
  const int null = ::open("/dev/null", O_WRONLY);
  if (saved_fd >= 0 && null >= 0) ::dup2(null, 2);
  if (null >= 0) ::close(null);
}

QuietStderr::~QuietStderr() {
  const std::lock_guard<std::mutex> lock(mutex);
  if (--holders > 0 || saved_fd < 0) return;
  std::fflush(stderr);
  ::dup2(saved_fd, 2);
  ::close(saved_fd);
  saved_fd = -1;
}

}  // namespace leo
