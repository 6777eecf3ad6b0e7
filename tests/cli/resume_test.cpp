// A run killed with SIGKILL and started again must end exactly where an uninterrupted run does.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <thread>

#include "leosim_process.h"
#include "temp_dir.h"

namespace {
namespace fs = std::filesystem;
using leo::testing::spawnLeosim;
using leo::testing::TempDir;
using leo::testing::waitExit;

int expectSameRun(const fs::path& a, const fs::path& b) { return leo::testing::expectSameFiles(a, b); }

// Runs scenario whole, then killed (SIGKILL) after each of the given segments and started again:
// every file of each resumed run must equal the whole run's.
void expectResumesExactly(const TempDir& dir, const fs::path& scenario, std::initializer_list<const char*> kill_after, int min_files) {
  const fs::path whole = dir.path() / "whole";
  ASSERT_EQ(waitExit(spawnLeosim({"run", scenario.string(), "--out", whole.string(), "--threads", "1"}, dir.path() / "whole.log")), 0);
  for (const char* after : kill_after) {
    SCOPED_TRACE(std::string("killed after segment ") + after);
    const fs::path killed = dir.path() / (std::string("killed") + after);
    const pid_t pid = spawnLeosim({"run", scenario.string(), "--out", killed.string(), "--threads", "1"}, dir.path() / "killed.log");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!fs::exists(killed / ".resume" / after / "state.bin") && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    kill(pid, SIGKILL);
    EXPECT_EQ(waitExit(pid), -SIGKILL);
    ASSERT_TRUE(fs::exists(killed / ".resume" / after / "state.bin"));
    if (fs::exists(killed / "summary.json")) continue;  // finished before the kill landed
    ASSERT_EQ(waitExit(spawnLeosim({"run", scenario.string(), "--out", killed.string(), "--threads", "2"}, dir.path() / "resumed.log")), 0)
        << leo::testing::readFile(dir.path() / "resumed.log");
    EXPECT_GT(expectSameRun(killed, whole), min_files);
    const std::string summary = leo::testing::readFile(killed / "summary.json");
    EXPECT_EQ(summary.find("\"resumed_after_segments\": 0"), std::string::npos) << summary;
    EXPECT_FALSE(fs::exists(killed / ".resume"));
  }
  // Run once more: finished, nothing redone.
  const std::string summary = leo::testing::readFile(whole / "summary.json");
  ASSERT_EQ(waitExit(spawnLeosim({"run", scenario.string(), "--out", whole.string()}, dir.path() / "again.log")), 0);
  EXPECT_EQ(leo::testing::readFile(whole / "summary.json"), summary);
}

TEST(Resume, KilledRunResumesToTheUninterruptedResultAfterAnySegment) {
  TempDir dir;
  // Eight 50 ms segments of the default run at 1 sample per pixel, with every event format: long
  // enough for the DVS state that a checkpoint once lost to change an event's time. After the
  // first, a middle and the last but one segment (it drifted only after some).
  const auto scenario = dir.write("short.yaml", std::string("extends: [") + LEOSIM_SOURCE_DIR + "/configs/scenarios/default.yaml, " +
                                                    LEOSIM_SOURCE_DIR + "/configs/presets/quality/legacy_4spp.yaml]\n" +
                                                    "run: {end_s: 0.4, samples_per_pixel: 1, max_depth: 2, segment_s: 0.05,\n"
                                                    "      event_formats: [txt, npy, aedat4]}\n");
  expectResumesExactly(dir, scenario, {"0000", "0003", "0005"}, 20);  // events in four formats, labels, APS frames, plots, ...
}

TEST(Resume, KilledRunWithFramesResumesToTheUninterruptedResult) {
  TempDir dir;
  // Ten 10 ms segments (one 100 Hz APS frame each) with the rendered frames written too.
  const auto scenario =
      dir.write("frames.yaml", std::string("extends: [") + LEOSIM_SOURCE_DIR + "/configs/scenarios/default.yaml, " + LEOSIM_SOURCE_DIR +
                                   "/configs/presets/quality/legacy_4spp.yaml]\n" +
                                   "sensor: {aps: {frame_rate_hz: 100, sub_frames_per_exposure: 2}}\n"
                                   "run: {end_s: 0.1, time_sampling: fixed, render_rate_hz: 100, samples_per_pixel: 1, max_depth: 2,\n"
                                   "      segment_s: 0.01, write_frames: true, event_formats: [npy]}\n");
  expectResumesExactly(dir, scenario, {"0004"}, 40);  // frames, their timestamps.csv, APS frames, events, ...
}

TEST(Resume, HeldApsExposuresCostNoFramesOfTheirOwnAndResumeExactly) {
  TempDir dir;
  // APS exposures every 10 ms held at their starts, on a 200 Hz grid: every start is a grid frame,
  // so the run renders the grid alone (21 frames), and a checkpoint after an exposure's start
  // resumes to the same result.
  const auto scenario =
      dir.write("held.yaml", std::string("extends: [") + LEOSIM_SOURCE_DIR + "/configs/scenarios/default.yaml, " + LEOSIM_SOURCE_DIR +
                                 "/configs/presets/quality/legacy_4spp.yaml]\n" +
                                 "sensor: {aps: {frame_rate_hz: 100, sub_frames_per_exposure: 0}}\n"
                                 "run: {end_s: 0.1, time_sampling: fixed, render_rate_hz: 200, samples_per_pixel: 1, max_depth: 2,\n"
                                 "      segment_s: 0.02, event_formats: [npy]}\n");
  expectResumesExactly(dir, scenario, {"0001"}, 10);
  const auto summary = nlohmann::json::parse(leo::testing::readFile(dir.path() / "whole" / "summary.json"));
  EXPECT_EQ(summary["render"]["frames"], 21) << summary["render"].dump();
  EXPECT_EQ(summary["saturation"]["frames"], 11) << summary["saturation"].dump();
}

TEST(Resume, TwoRunsAreByteIdenticalButForTheirTimingsWhateverTheThreads) {
  TempDir dir;
  const auto scenario =
      dir.write("short.yaml", std::string("extends: [") + LEOSIM_SOURCE_DIR + "/configs/scenarios/default.yaml, " + LEOSIM_SOURCE_DIR +
                                  "/configs/presets/quality/legacy_4spp.yaml]\n" +
                                  "run: {start_s: 2, end_s: 2.03, render_rate_hz: 200, samples_per_pixel: 1, max_depth: 2,\n"
                                  "      write_frames: true, event_formats: [txt, npy, aedat4]}\n");
  const fs::path one = dir.path() / "one", two = dir.path() / "two";
  ASSERT_EQ(waitExit(spawnLeosim({"run", scenario.string(), "--out", one.string(), "--threads", "1"}, dir.path() / "one.log")), 0);
  ASSERT_EQ(waitExit(spawnLeosim({"run", scenario.string(), "--out", two.string(), "--threads", "2"}, dir.path() / "two.log")), 0);
  EXPECT_GT(expectSameRun(one, two), 20);  // events in four formats, labels, frames, APS frames, plots, ...
}

TEST(Resume, AFinishedRunWithOtherSettingsIsRefusedOrReplacedWhole) {
  TempDir dir;
  const std::string base = std::string("extends: [") + LEOSIM_SOURCE_DIR + "/configs/scenarios/default.yaml, " + LEOSIM_SOURCE_DIR +
                           "/configs/presets/quality/legacy_4spp.yaml]\n";
  const auto a = dir.write("a.yaml", base + "run: {end_s: 0.02, samples_per_pixel: 1, max_depth: 1, event_formats: [txt]}\n");
  const auto b = dir.write("b.yaml", base + "run: {end_s: 0.02, samples_per_pixel: 2, max_depth: 1}\n");
  const fs::path out = dir.path() / "out";
  ASSERT_EQ(waitExit(spawnLeosim({"run", a.string(), "--out", out.string()}, dir.path() / "a.log")), 0);
  const std::string summary = leo::testing::readFile(out / "summary.json");
  ASSERT_EQ(waitExit(spawnLeosim({"run", b.string(), "--out", out.string()}, dir.path() / "b.log")), 2);
  EXPECT_NE(leo::testing::readFile(dir.path() / "b.log").find(out.string() + ": holds a finished run with other settings"),
            std::string::npos)
      << leo::testing::readFile(dir.path() / "b.log");
  EXPECT_EQ(leo::testing::readFile(out / "summary.json"), summary);
  ASSERT_EQ(waitExit(spawnLeosim({"run", b.string(), "--out", out.string(), "--replace"}, dir.path() / "b.log")), 0);
  EXPECT_NE(leo::testing::readFile(out / "summary.json"), summary);
  EXPECT_FALSE(fs::exists(out / "events.txt")) << "the old run's events.txt stayed beside the new run's events.h5";
}

TEST(Resume, AnUnfinishedRunWithOtherSettingsIsRefused) {
  TempDir dir;
  const std::string base = std::string("extends: [") + LEOSIM_SOURCE_DIR + "/configs/scenarios/default.yaml, " + LEOSIM_SOURCE_DIR +
                           "/configs/presets/quality/legacy_4spp.yaml]\n";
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
