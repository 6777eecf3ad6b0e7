#pragma once
// A fuzz target's reader run as production runs it in a child (isolated_reader.h), in a server
// process the target keeps, for readers built on a library that trusts a file's sizes (libhdf5,
// ROS's bag library): production turns a fault inside that library into an InputError.
//
// Fuzzed through production's child, a target would be blind twice: a fault in leosim's own reader
// (ASan's report, in the child) would be an InputError too, and the child's coverage would never
// reach libFuzzer; and a fork per input runs ~50 inputs/s (HDF5) or ~8 (bags) here. So:
//  - one server process reads input after input (restarted after a fault, and every kServedPerServer
//    inputs, since the libraries keep a little memory on some failures);
//  - it counts coverage in the event readers' counters and hands them over in shared memory;
//  - where it dies (a sanitizer's report, a fatal signal) or is stopped (too slow, too much memory),
//    its own stack says who failed: the innermost frame the target's LibraryFaultServer names as the
//    library's, or one in the event readers' library, decides. The library's faults are what
//    production turns into an InputError; leosim's are findings, and this process aborts so that
//    libFuzzer keeps the input.
// A target includes this once, fills g_fault_server in LLVMFuzzerInitialize (after
// initialiseLibraryFaultServer) and calls readInServer from LLVMFuzzerTestOneInput.
#include <dlfcn.h>
#include <execinfo.h>
#include <poll.h>
#include <sanitizer/common_interface_defs.h>
#include <signal.h>
#include <time.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "leo/core/time.h"

#include "fuzz_input_file.h"

extern "C" void leoFuzzEventReaderCounters(std::uint8_t** begin, std::uint8_t** end);

namespace {

constexpr int kLibraryFault = 73;   // the server's exit status when the library failed
constexpr int kReaderStopped = 74;  // ... when it was stopped inside leosim's reader
constexpr int kServedPerServer = 2000;
// Times are the server's CPU time, not the clock's: a campaign shares the machine with builds and
// benchmarks (at a lower priority), and a starved server is not a slow reader.
constexpr double kInputTimeout_cpu_s = 2.0;  // production stops at 30 s without progress; here a loop costs that much each time
// A server that waits without computing (a lock, a read) is stopped too, after long enough for one
// starved by busier neighbours (a build beside the campaign gives it ~1 % of a core) to finish.
constexpr double kInputTimeout_wall_s = 300.0;
constexpr int kStopWait_s = 60;  // for a stopped server to print its stack and exit, starved or not
constexpr std::size_t kServerMemoryBytes = std::size_t{4} << 30;

std::uint8_t *g_counters_begin = nullptr, *g_counters_end = nullptr;  // the readers' counters, same address in both processes
// What the server hands back for one input, in shared memory: its CPU time, then its counts.
struct SharedReport {
  double cpu_s;
  std::uint8_t counters[1];
};
SharedReport* g_report = nullptr;
std::filesystem::path g_input;

// What a target tells the server: its name (for messages), which stack frames are the library's
// (the innermost such frame, before any of the readers' library, blames the library), and the read.
struct LibraryFaultServer {
  const char* target = "";
  bool (*isLibraryFrame)(const Dl_info& frame) = nullptr;
  void (*read)(const std::filesystem::path& input) = nullptr;
  // An input that takes longer than this is run but kept out of the corpus, lest mutated slow
  // inputs bring a campaign to a crawl (libhdf5 walking a corrupt B-tree: from ~300 inputs/s to 2).
  double slow_input_cpu_s = 0.005;
};
LibraryFaultServer g_fault_server;

enum class Culprit { kLibrary, kReader, kUnknown };

// A standard-library template (a vector's growth, a string's copy), wherever it was instantiated: not
// the culprit but its caller, as libc's frames are.
bool isStandardLibraryFrame(const Dl_info& frame) {
  if (!frame.dli_sname) return false;
  for (const char* std_namespace : {"_ZNSt", "_ZNKSt", "_ZSt", "_ZN9__gnu_cxx", "_ZNK9__gnu_cxx"})
    if (std::strncmp(frame.dli_sname, std_namespace, std::strlen(std_namespace)) == 0) return true;
  return false;
}

// The innermost frame of this thread's stack that is the library's or in the event readers' library
// (frames in the target, the sanitizers' runtime, libc, the standard library's templates and the like
// are passed over).
Culprit culpritOnThisStack() {
  void* frames[128];
  const int n = backtrace(frames, 128);
  Dl_info readers{};
  dladdr(reinterpret_cast<void*>(&leoFuzzEventReaderCounters), &readers);
  for (int i = 0; i < n; ++i) {
    Dl_info info{};
    if (!dladdr(frames[i], &info) || !info.dli_fname) continue;
    if (isStandardLibraryFrame(info)) continue;
    if (g_fault_server.isLibraryFrame(info)) return Culprit::kLibrary;
    if (info.dli_fbase == readers.dli_fbase) return Culprit::kReader;
  }
  return Culprit::kUnknown;
}

// A sanitizer's report, after it is printed: a fault in the library ends the server quietly; any other
// goes on to the sanitizer's exit status, a finding.
void onSanitizerDeath() {
  if (culpritOnThisStack() == Culprit::kLibrary) _exit(kLibraryFault);
}

// The parent stops a slow or swelling server with SIGUSR1: where it is decides.
void onStop(int) {
  if (culpritOnThisStack() == Culprit::kLibrary) _exit(kLibraryFault);
  static const char note[] = ": the server was stopped (too slow or too much memory) here:\n";
  (void)!::write(2, g_fault_server.target, std::strlen(g_fault_server.target));
  (void)!::write(2, note, sizeof note - 1);
  __sanitizer_print_stack_trace();
  _exit(kReaderStopped);
}

// A fatal signal the sanitizers leave to others (an assert's SIGABRT in ROS's bag library): the
// library's ends the server quietly; any other is a finding, after its stack, by the signal again
// with its default action (libFuzzer's handlers, inherited from the target, would report it as the
// target's own crash).
void onFatalSignal(int signal_number) {
  if (culpritOnThisStack() == Culprit::kLibrary) _exit(kLibraryFault);
  __sanitizer_print_stack_trace();
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + leo::kSecondsPerNs * static_cast<double>(t.tv_nsec);
}

// Another process's CPU time so far (user + system), from /proc; clock ticks, 10 ms apart.
double cpuSecondsOf(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(stat, line);
  const auto name_end = line.rfind(')');  // the command name may hold spaces
  if (name_end == std::string::npos) return 0;
  std::istringstream fields(line.substr(name_end + 2));
  std::string skip;
  for (int i = 3; i < 14; ++i) fields >> skip;  // state .. cmajflt: fields 3 to 13
  double user_ticks = 0, system_ticks = 0;
  fields >> user_ticks >> system_ticks;
  return (user_ticks + system_ticks) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

[[noreturn]] void serve(int from_parent, int to_parent) {
  __sanitizer_set_death_callback(onSanitizerDeath);
  struct sigaction stop {};
  stop.sa_handler = onStop;
  sigaction(SIGUSR1, &stop, nullptr);
  struct sigaction fatal {};
  fatal.sa_handler = onFatalSignal;
  for (const int signal_number : {SIGABRT, SIGBUS, SIGFPE, SIGILL}) sigaction(signal_number, &fatal, nullptr);
  const std::size_t n = static_cast<std::size_t>(g_counters_end - g_counters_begin);
  for (char go = 0; ::read(from_parent, &go, 1) == 1;) {
    std::memset(g_counters_begin, 0, n);
    const double started_s = cpuSeconds();
    try {
      g_fault_server.read(g_input);
    } catch (const std::exception&) {  // what production's child hands back as an InputError
    }
    g_report->cpu_s = cpuSeconds() - started_s;
    std::memcpy(g_report->counters, g_counters_begin, n);
    if (::write(to_parent, "d", 1) != 1) break;
  }
  _exit(0);
}

struct Server {
  pid_t pid = -1;
  int to_server = -1, from_server = -1;
  int served = 0;
};
Server g_server;

void start() {
  int down[2], up[2];
  if (::pipe(down) != 0 || ::pipe(up) != 0) std::abort();
  const pid_t pid = ::fork();
  if (pid < 0) std::abort();
  if (pid == 0) {
    ::close(down[1]), ::close(up[0]);
    serve(down[0], up[1]);
  }
  ::close(down[0]), ::close(up[1]);
  g_server = {pid, down[1], up[0], 0};
}

std::size_t residentBytes(pid_t pid) {
  std::ifstream statm("/proc/" + std::to_string(pid) + "/statm");
  std::size_t size = 0, resident = 0;
  statm >> size >> resident;
  return resident * static_cast<std::size_t>(sysconf(_SC_PAGE_SIZE));
}

// The server's end: a library fault is let go (production makes it an InputError), anything else is
// a finding.
void reap(bool stop) {
  int status = 0;
  pid_t reaped = 0;
  // libFuzzer's timer (SIGALRM, every second) interrupts waitpid: EINTR is asked again.
  auto wait = [&](int options) {
    pid_t r;
    while ((r = ::waitpid(g_server.pid, &status, options)) < 0 && errno == EINTR) {
    }
    return r;
  };
  if (stop) {
    ::kill(g_server.pid, SIGUSR1);
    for (int i = 0; i < 10 * kStopWait_s && (reaped = wait(WNOHANG)) == 0; ++i) ::usleep(100'000);
    if (reaped == 0) ::kill(g_server.pid, SIGKILL);  // its stack could not be had: a finding
  }
  if (reaped == 0) reaped = wait(0);
  ::close(g_server.to_server), ::close(g_server.from_server);
  g_server = {};
  if (reaped < 0) std::abort();
  if ((WIFEXITED(status) && (WEXITSTATUS(status) == kLibraryFault || WEXITSTATUS(status) == 0))) return;
  std::fprintf(stderr, "%s: leosim's reader failed in the server (%s %d; its report is above)\n", g_fault_server.target,
               WIFSIGNALED(status) ? "signal" : "exit status", WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
  std::abort();
}

// The input (written to `input`) through the server, its coverage added to this process's counters. Returns whether it
// was quick.
bool readInServer(const std::filesystem::path& input) {
  g_input = input;
  if (g_server.pid < 0) start();
  const auto started = std::chrono::steady_clock::now();
  const double server_cpu_s = cpuSecondsOf(g_server.pid);
  if (::write(g_server.to_server, "g", 1) != 1) return reap(false), false;
  for (;;) {
    pollfd pfd{g_server.from_server, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, 100);
    if (ready < 0 && errno == EINTR) continue;
    if (ready > 0) {
      char done = 0;
      if (::read(g_server.from_server, &done, 1) != 1) return reap(false), false;
      break;
    }
    const double waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (cpuSecondsOf(g_server.pid) - server_cpu_s > kInputTimeout_cpu_s || waited_s > kInputTimeout_wall_s ||
        residentBytes(g_server.pid) > kServerMemoryBytes)
      return reap(true), false;
  }
  const double took_cpu_s = g_report->cpu_s;
  for (std::uint8_t *mine = g_counters_begin, *theirs = g_report->counters; mine < g_counters_end; ++mine, ++theirs)
    *mine = static_cast<std::uint8_t>(std::min(255, *mine + *theirs));
  if (++g_server.served == kServedPerServer) {
    ::close(g_server.to_server);  // the server's read ends: it exits 0
    reap(false);
  }
  return took_cpu_s < g_fault_server.slow_input_cpu_s;
}

// Before the first input: the shared report, the unwinder loaded, SIGPIPE ignored.
void initialiseLibraryFaultServer() {
  leoFuzzEventReaderCounters(&g_counters_begin, &g_counters_end);
  const std::size_t n = static_cast<std::size_t>(g_counters_end - g_counters_begin);
  void* shared = ::mmap(nullptr, offsetof(SharedReport, counters) + n + 1, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED) std::abort();
  g_report = static_cast<SharedReport*>(shared);
  void* warm[1];
  backtrace(warm, 1);  // loads the unwinder now, not inside a dying server
  ::signal(SIGPIPE, SIG_IGN);
}

}  // namespace
