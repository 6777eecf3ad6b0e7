// A run killed with SIGKILL and started again must end exactly where an uninterrupted run does.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <fcntl.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "temp_dir.h"

extern char** environ;

namespace {
namespace fs = std::filesystem;
using leo::testing::TempDir;

pid_t spawnLeosim(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  std::string exe = LEOSIM_CLI_PATH;
  argv.push_back(exe.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

int waitExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// detections.csv without its stage-timing columns (wall-clock times differ between runs).
std::string detectionsWithoutTimings(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    const auto cut = [&] {
      size_t p = 0;
      for (int k = 0; k < 25 && p != std::string::npos; ++k) p = line.find(',', p + 1);
      return p;
    }();
    out += line.substr(0, cut) + "\n";
  }
  return out;
}

TEST(Resume, KilledRunResumesToTheUninterruptedResult) {
  TempDir dir;
  // Ten 10 ms segments (one 100 Hz APS frame each), small enough to run in a few seconds.
  const auto scenario = dir.write("short.yaml", std::string("extends: ") + LEOSIM_SOURCE_DIR + "/configs/scenarios/default.yaml\n" +
                                                    "sensor: {aps: {frame_rate_hz: 100, sub_frames_per_exposure: 2}}\n"
                                                    "run: {end_s: 0.1, render_rate_hz: 100, samples_per_pixel: 1, max_depth: 2, segment_s: 0.01,\n"
                                                    "      event_formats: [npy], write_animation: false}\n");
  const fs::path whole = dir.path() / "whole", killed = dir.path() / "killed";
  ASSERT_EQ(waitExit(spawnLeosim({"run", scenario.string(), "--out", whole.string(), "--threads", "1"}, dir.path() / "whole.log")), 0);

  const pid_t pid = spawnLeosim({"run", scenario.string(), "--out", killed.string(), "--threads", "1"}, dir.path() / "killed.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(killed / ".resume/0003/state.bin") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  EXPECT_EQ(waitExit(pid), -SIGKILL);
  ASSERT_TRUE(fs::exists(killed / ".resume/0003/state.bin"));
  ASSERT_FALSE(fs::exists(killed / "summary.json"));

  ASSERT_EQ(waitExit(spawnLeosim({"run", scenario.string(), "--out", killed.string(), "--threads", "2"}, dir.path() / "resumed.log")), 0)
      << leo::testing::readFile(dir.path() / "resumed.log");
  for (const char* f : {"events.npy", "labels.csv", "saturation.csv", "aps/000002.png", "aps/000007.png", "aps/000007.exr"})
    EXPECT_TRUE(leo::testing::readFile(killed / f) == leo::testing::readFile(whole / f)) << f;
  EXPECT_EQ(detectionsWithoutTimings(killed / "detections.csv"), detectionsWithoutTimings(whole / "detections.csv"));
  const std::string summary = leo::testing::readFile(killed / "summary.json");
  EXPECT_EQ(summary.find("\"resumed_after_segments\": 0"), std::string::npos) << summary;
  EXPECT_FALSE(fs::exists(killed / ".resume"));

  // Run once more: finished, nothing redone. With other settings: refused while unfinished.
  ASSERT_EQ(waitExit(spawnLeosim({"run", scenario.string(), "--out", killed.string()}, dir.path() / "again.log")), 0);
  EXPECT_EQ(leo::testing::readFile(killed / "summary.json"), summary);
}

// summary.json or manifest.json without the fields that say how long and when a run ran.
std::string withoutTimings(const fs::path& json_file) {
  nlohmann::json j = nlohmann::json::parse(leo::testing::readFile(json_file));
  j.erase("timing");
  j.erase("started_utc");
  j.erase("finished_utc");
  if (j.contains("command")) j.erase("command");  // names the output folder
  return j.dump(1);
}

TEST(Resume, TwoRunsAreByteIdenticalButForTheirTimingsWhateverTheThreads) {
  TempDir dir;
  const auto scenario = dir.write("short.yaml", std::string("extends: ") + LEOSIM_SOURCE_DIR + "/configs/scenarios/default.yaml\n" +
                                                    "run: {start_s: 2, end_s: 2.03, render_rate_hz: 200, samples_per_pixel: 1, max_depth: 2,\n"
                                                    "      write_frames: true, event_formats: [txt, npy, aedat4]}\n");
  const fs::path one = dir.path() / "one", two = dir.path() / "two";
  ASSERT_EQ(waitExit(spawnLeosim({"run", scenario.string(), "--out", one.string(), "--threads", "1"}, dir.path() / "one.log")), 0);
  ASSERT_EQ(waitExit(spawnLeosim({"run", scenario.string(), "--out", two.string(), "--threads", "2"}, dir.path() / "two.log")), 0);
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(one)) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), one);
    ++files;
    if (rel == "summary.json" || rel == "manifest.json") {
      EXPECT_EQ(withoutTimings(one / rel), withoutTimings(two / rel)) << rel;
    } else if (rel == "detections.csv") {
      EXPECT_EQ(detectionsWithoutTimings(one / rel), detectionsWithoutTimings(two / rel));
    } else {
      EXPECT_TRUE(leo::testing::readFile(one / rel) == leo::testing::readFile(two / rel)) << rel << " differs";
    }
  }
  EXPECT_GT(files, 20);  // events in four formats, labels, frames, APS frames, plots, ...
}

TEST(Resume, AnUnfinishedRunWithOtherSettingsIsRefused) {
  TempDir dir;
  const std::string base = std::string("extends: ") + LEOSIM_SOURCE_DIR + "/configs/scenarios/default.yaml\n";
  const auto a = dir.write("a.yaml", base + "run: {end_s: 0.02, samples_per_pixel: 1, max_depth: 1, segment_s: 0.01}\n");
  const auto b = dir.write("b.yaml", base + "run: {end_s: 0.02, samples_per_pixel: 2, max_depth: 1, segment_s: 0.01}\n");
  const fs::path out = dir.path() / "out";
  fs::create_directories(out / ".resume");
  // A checkpoint left by a's run: its key file is what a fresh run of a writes first.
  const pid_t pid = spawnLeosim({"run", a.string(), "--out", out.string()}, dir.path() / "a.log");
  while (!fs::exists(out / ".resume/key.json")) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(pid, SIGKILL);
  waitExit(pid);
  if (fs::exists(out / "summary.json")) GTEST_SKIP() << "the run finished before it could be killed";
  ASSERT_EQ(waitExit(spawnLeosim({"run", b.string(), "--out", out.string()}, dir.path() / "b.log")), 2);
  const std::string message = leo::testing::readFile(dir.path() / "b.log");
  EXPECT_NE(message.find(out.string() + ": holds an unfinished run with other settings"), std::string::npos) << message;
}

}  // namespace
