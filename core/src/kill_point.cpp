#include "leo/core/kill_point.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "leo/core/error.h"

namespace leo {
namespace {

// 0: never.
std::uint64_t killAfter(const char* variable) {
  const char* text = std::getenv(variable);
  if (!text || !*text) return 0;
  const std::string s(text);
  if (s.find_first_not_of("0123456789") == std::string::npos && s.size() < 19 && std::stoull(s) > 0) return std::stoull(s);
  throw InputError(std::string("environment variable ") + variable + ": expected a positive integer, got '" + s + "'");
}

void countAndMaybeKill(std::atomic<std::uint64_t>& count, std::uint64_t after) {
  if (after != 0 && ++count == after) {
    ::kill(::getpid(), SIGKILL);
    ::pause();  // SIGKILL cannot be caught: never returns
  }
}

}  // namespace

void killPointAfterFrame() {
  static const std::uint64_t after = killAfter("LEOSIM_KILL_AFTER_FRAMES");
  static std::atomic<std::uint64_t> count{0};
  countAndMaybeKill(count, after);
}

void killPointAfterSegment() {
  static const std::uint64_t after = killAfter("LEOSIM_KILL_AFTER_SEGMENTS");
  static std::atomic<std::uint64_t> count{0};
  countAndMaybeKill(count, after);
}

}  // namespace leo
