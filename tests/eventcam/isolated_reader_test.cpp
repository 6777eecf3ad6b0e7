#include "io/isolated_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include "leo/core/error.h"

namespace leo::eventcam {
namespace {

std::string errorOf(const std::function<std::string()>& work, IsolationLimits limits = {}) {
  try {
    runIsolated(work, limits, "f.h5");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(IsolatedReader, HandsBackWhatTheChildStreamedAndReturned) {
  const IsolatedResult r = runIsolated(
      [] {
        for (int i = 0; i < 3; ++i) sendToParent("abc", 3), heartbeat();
        return std::string("done");
      },
      {}, "f.h5");
  EXPECT_EQ(r.streamed, "abcabcabc");
  EXPECT_EQ(r.returned, "done");
}

TEST(IsolatedReader, TheChildsInputErrorComesBackAsItIs) {
  EXPECT_EQ(errorOf([]() -> std::string { throw InputError("f.h5: no dataset 'events'"); }), "f.h5: no dataset 'events'");
}

TEST(IsolatedReader, ACrashIsAnErrorNamingTheFile) {
  EXPECT_EQ(errorOf([]() -> std::string {
              std::raise(SIGSEGV);
              return "";
            }),
            "f.h5: the HDF5 library failed on it (signal 11: corrupt)");
}

TEST(IsolatedReader, WhatAFailingLibrarySaidIsFoldedIntoTheOneLine) {
  EXPECT_EQ(errorOf([]() -> std::string {
              std::fputs("a warning first\nbuffer.cpp:78: ensureCapacity: Assertion `buffer_' failed.\n", stderr);
              std::fflush(stderr);
              std::raise(SIGABRT);
              return "";
            }),
            "f.h5: the HDF5 library failed on it (signal 6: corrupt; it said: buffer.cpp:78: ensureCapacity: Assertion `buffer_' failed.)");
}

TEST(IsolatedReader, WhatASucceedingLibraryWarnedOfReachesTheUser) {
  testing::internal::CaptureStderr();
  const IsolatedResult r = runIsolated(
      [] {
        std::fputs("the library's warning\n", stderr);
        std::fflush(stderr);
        return std::string("read");
      },
      {}, "f.h5");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "the library's warning\n");
  EXPECT_EQ(r.returned, "read");
}

TEST(IsolatedReader, SilenceIsStopped) {
  IsolationLimits limits;
  limits.silence_s = 0.3;
  EXPECT_EQ(errorOf(
                []() -> std::string {
                  for (;;) pause();
                },
                limits),
            "f.h5: the HDF5 library made no progress on it for 0.3 s (corrupt: stopped)");
}

TEST(IsolatedReader, HeartbeatsKeepASlowReadAlive) {
  IsolationLimits limits;
  limits.silence_s = 0.3;
  const IsolatedResult r = runIsolated(
      [] {
        for (int i = 0; i < 8; ++i) usleep(100'000), heartbeat();
        return std::string("slow but alive");
      },
      limits, "f.h5");
  EXPECT_EQ(r.returned, "slow but alive");
}

#if !defined(__SANITIZE_ADDRESS__)
TEST(IsolatedReader, AllocationPastTheLimitFailsInTheChildOnly) {
  IsolationLimits limits;
  limits.memory_bytes = std::size_t{256} << 20;
  EXPECT_EQ(errorOf(
                [] {
                  std::vector<char> big(std::size_t{1} << 30, 1);  // 1 GiB against a 256 MiB budget
                  return std::string(1, big[12345]);
                },
                limits),
            "f.h5: reading it needs more than the 0.25 GiB of memory leosim allows (corrupt, or larger than it reads)");
}
#endif

}  // namespace
}  // namespace leo::eventcam
