#include "isolated_reader.h"

#include <fmt/format.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <new>
#include <stdexcept>

#include "leo/core/error.h"

#if defined(__SANITIZE_ADDRESS__)
#define LEO_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LEO_UNDER_ASAN 1
#endif
#endif

namespace leo::eventcam {
namespace {

// Messages from the child: a kind byte, an 8-byte length, the payload.
constexpr char kHeartbeat = 'H', kData = 'D', kResult = 'R', kInputError = 'E', kOtherError = 'X';

int g_child_fd = -1;  // the write end in a child; -1 elsewhere

bool writeAll(int fd, const void* data, std::size_t n) {
  const auto* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w, n -= static_cast<std::size_t>(w);
  }
  return true;
}

void send(char kind, const void* payload, std::size_t bytes) {
  const std::uint64_t n = bytes;
  if (!writeAll(g_child_fd, &kind, 1) || !writeAll(g_child_fd, &n, sizeof n) || !writeAll(g_child_fd, payload, bytes)) _exit(3);
}
void send(char kind, const std::string& payload) { send(kind, payload.data(), payload.size()); }

// Where there is no child: what sendToParent hands over.
std::string* g_local_stream = nullptr;

[[noreturn]] void runChild(int fd, const std::function<std::string()>& work, const IsolationLimits& limits) {
  g_child_fd = fd;
#ifndef LEO_UNDER_ASAN  // ASan reserves terabytes of address space for its shadow
  // On top of what the process already maps (its libraries, a parent's heap): the budget is the
  // reader's.
  std::size_t mapped = 0;
  if (FILE* statm = std::fopen("/proc/self/statm", "r")) {
    unsigned long pages = 0;
    if (std::fscanf(statm, "%lu", &pages) == 1) mapped = static_cast<std::size_t>(pages) * static_cast<std::size_t>(sysconf(_SC_PAGE_SIZE));
    std::fclose(statm);
  }
  const rlimit memory{mapped + limits.memory_bytes, mapped + limits.memory_bytes};
  setrlimit(RLIMIT_AS, &memory);
#endif
  try {
    send(kResult, work());
  } catch (const InputError& e) {
    send(kInputError, e.what());
  } catch (const std::bad_alloc&) {
    send(kOtherError, fmt::format("reading it needs more than the {:.3g} GiB of memory leosim allows (corrupt, or larger than it reads)",
                                  static_cast<double>(limits.memory_bytes) / static_cast<double>(std::size_t{1} << 30)));
  } catch (const std::exception& e) {
    send(kOtherError, e.what());
  }
  _exit(0);  // no destructors, no leak check: the child's heap dies with it
}

// Reads exactly n bytes, waiting at most silence_s for each part; false at the end of the stream.
enum class ReadStatus { kOk, kClosed, kSilent };
ReadStatus readExactly(int fd, void* data, std::size_t n, double silence_s) {
  auto* p = static_cast<char*>(data);
  while (n > 0) {
    pollfd pfd{fd, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, static_cast<int>(silence_s * 1000.0));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) return ReadStatus::kSilent;
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return ReadStatus::kClosed;
    p += r, n -= static_cast<std::size_t>(r);
  }
  return ReadStatus::kOk;
}

// What the child wrote to its stderr (a library's assertion, its diagnostics), up to 64 KiB.
std::string childSaid(int said_fd) {
  std::string said;
  if (said_fd < 0 || ::lseek(said_fd, 0, SEEK_SET) != 0) return said;
  char buffer[4096];
  for (ssize_t r; said.size() < (std::size_t{64} << 10) && (r = ::read(said_fd, buffer, sizeof buffer)) != 0;) {
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) break;
    said.append(buffer, static_cast<std::size_t>(r));
  }
  return said;
}

// The last line a failed child wrote, for its one-line error: what a library asserted is the best
// clue to what in the file it choked on.
std::string lastLine(const std::string& said) {
  const std::size_t end = said.find_last_not_of("\n\r \t");
  if (end == std::string::npos) return "";
  const std::size_t begin = said.find_last_of('\n', end) + 1;  // npos + 1 == 0
  std::string line = said.substr(begin, end + 1 - begin);
  constexpr std::size_t kLongest = 200;
  if (line.size() > kLongest) line = line.substr(0, kLongest) + "…";
  return line;
}

std::string describe(int status, const std::string& library, const std::string& said) {
  const std::string why = WIFSIGNALED(status) ? fmt::format("signal {}", WTERMSIG(status))
                          : WIFEXITED(status) ? fmt::format("exit {}", WEXITSTATUS(status))
                                              : std::string("stopped");
  const std::string last = lastLine(said);
  if (last.empty()) return fmt::format("{} failed on it ({}: corrupt)", library, why);
  return fmt::format("{} failed on it ({}: corrupt; it said: {})", library, why, last);
}

}  // namespace

void heartbeat() {
  if (g_child_fd >= 0) send(kHeartbeat, "");
}

void sendToParent(const void* data, std::size_t bytes) {
  if (g_child_fd >= 0)
    send(kData, data, bytes);
  else if (g_local_stream)
    g_local_stream->append(static_cast<const char*>(data), bytes);
}

namespace {
IsolatedResult runHere(const std::function<std::string()>& work) {
  IsolatedResult r;
  g_local_stream = &r.streamed;
  try {
    r.returned = work();
  } catch (...) {
    g_local_stream = nullptr;
    throw;
  }
  g_local_stream = nullptr;
  return r;
}
}  // namespace

IsolatedResult runIsolated(const std::function<std::string()>& work, const IsolationLimits& limits, const std::string& what) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return runHere(work);
  // The child's stderr, kept apart: a library that asserts on a corrupt file would otherwise add its
  // own lines to leosim's one.
  const int said_fd = ::memfd_create("leosim-reader-stderr", MFD_CLOEXEC);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]), ::close(fds[1]);
    if (said_fd >= 0) ::close(said_fd);
    return runHere(work);
  }
  if (pid == 0) {
    ::close(fds[0]);
    if (said_fd >= 0) ::dup2(said_fd, STDERR_FILENO);
    runChild(fds[1], work, limits);
  }
  ::close(fds[1]);
  IsolatedResult result;
  char kind = 0;
  bool complete = false;  // a final message arrived whole
  std::string payload, failure;
  for (;;) {
    std::uint64_t n = 0;
    ReadStatus st = readExactly(fds[0], &kind, 1, limits.silence_s);
    if (st == ReadStatus::kOk) st = readExactly(fds[0], &n, sizeof n, limits.silence_s);
    std::string& into = kind == kData ? result.streamed : payload;
    const std::size_t at = kind == kData ? into.size() : 0;
    if (st == ReadStatus::kOk) {
      into.resize(at + n);
      st = readExactly(fds[0], into.data() + at, n, limits.silence_s);
    }
    if (st == ReadStatus::kSilent) {
      ::kill(pid, SIGKILL);
      failure = fmt::format("{} made no progress on it for {:g} s (corrupt: stopped)", limits.library, limits.silence_s);
    }
    if (st != ReadStatus::kOk) break;
    if (kind != kHeartbeat && kind != kData) {
      complete = true;
      break;
    }
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const std::string said = childSaid(said_fd);
  if (said_fd >= 0) ::close(said_fd);
  if (!failure.empty()) throw InputError(what + ": " + failure);
  if (complete && kind == kResult && WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    // A reader that succeeded: what the library warned of is the user's to see, as if it ran here.
    if (!said.empty()) (void)!::write(STDERR_FILENO, said.data(), said.size());
    result.returned = std::move(payload);
    return result;
  }
  if (complete && kind == kInputError) throw InputError(payload);
  if (complete && kind == kOtherError) throw InputError(what + ": " + payload);
  throw InputError(what + ": " + describe(status, limits.library, said));
}

EventStream readEventsIsolated(const std::function<EventFileInfo()>& read, const IsolationLimits& limits, const std::string& what,
                               EventFileInfo* info) {
  const IsolatedResult r = runIsolated(
      [&] {
        const EventFileInfo size = read();
        return std::string(reinterpret_cast<const char*>(&size), sizeof size);
      },
      limits, what);
  if (r.returned.size() != sizeof(EventFileInfo) || r.streamed.size() % sizeof(Event) != 0)
    throw std::logic_error(what + ": the reading process handed back a malformed result");
  if (info) std::memcpy(info, r.returned.data(), sizeof *info);
  EventStream events(r.streamed.size() / sizeof(Event));
  if (!events.empty()) std::memcpy(events.data(), r.streamed.data(), r.streamed.size());
  return events;
}

}  // namespace leo::eventcam
