// What docs/outputs.md promises of resuming and reproducing, at the quality users run (the default
// scenario's own settings): a run killed anywhere (on any checkpoint, inside segments, twice in a
// row) and started again ends with the uninterrupted run's files, byte for byte, whatever the thread
// count; so do a dataset, a lighting study and a benchmark built in shards, each shard killed and
// started again. The kills land exactly where asked (core/kill_point.h), not where a timer happens
// to. LEOSIM_RESUME_END_S and LEOSIM_RESUME_SEGMENT_S scale the run case up from 0.15 s in 50 ms
// segments (docs/outputs.md gives the figures: 0.8 s in segments of 0.05, 0.1 and 0.2 s).
#include <gtest/gtest.h>
#include <signal.h>

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "leosim_process.h"
#include "temp_dir.h"

namespace {
namespace fs = std::filesystem;
using leo::testing::expectSameFiles;
using leo::testing::readFile;
using leo::testing::runLeosim;
using leo::testing::TempDir;

const std::string kSource = LEOSIM_SOURCE_DIR;
const std::string kDefaultScenario = kSource + "/configs/scenarios/default.yaml";

double fromEnvironment(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::stod(v) : fallback;
}

std::string killAfterFrames(long n) { return "LEOSIM_KILL_AFTER_FRAMES=" + std::to_string(n); }
std::string killAfterSegments(long n) { return "LEOSIM_KILL_AFTER_SEGMENTS=" + std::to_string(n); }

// One way of stopping a command: the kill points of each start but the last, which runs to the end.
struct Interruption {
  std::string name;
  std::vector<std::string> kills;
};

// `command` killed at each of `kills` in turn, each time started again, then run to its end.
void killAtEachThenFinish(const std::vector<std::string>& command, const fs::path& log, const std::vector<std::string>& kills) {
  for (const std::string& kill : kills)
    ASSERT_EQ(runLeosim(command, log, {kill}), -SIGKILL) << kill << " did not stop it: " << readFile(log);
  ASSERT_EQ(runLeosim(command, log), 0) << readFile(log);
}

// `args` run once per interruption into a folder of its own, killed at each of its points and
// started again, then compared with `whole`, file by file.
void expectEachInterruptionEndsAsTheWhole(const TempDir& dir, const std::vector<std::string>& args, const fs::path& whole,
                                          const std::vector<Interruption>& interruptions, int min_files) {
  for (const Interruption& how : interruptions) {
    SCOPED_TRACE(how.name);
    const fs::path out = dir.path() / how.name;
    std::vector<std::string> command = args;
    command.insert(command.end(), {"--out", out.string(), "--threads", "2"});
    ASSERT_NO_FATAL_FAILURE(killAtEachThenFinish(command, dir.path() / (how.name + ".log"), how.kills));
    EXPECT_GE(expectSameFiles(out, whole), min_files);
    fs::remove_all(out);
  }
}

// A sharding build (`args`: a dataset, a study, a benchmark) made whole into DIR/whole, then in two
// shards into DIR/sharded, shard 1 on two threads and shard 0 on one, each killed at each of its
// points and started again: the two folders hold the same files.
void expectKilledShardsBuildTheWhole(const TempDir& dir, const std::vector<std::string>& args, const std::vector<std::string>& shard1_kills,
                                     const std::vector<std::string>& shard0_kills) {
  const fs::path whole = dir.path() / "whole", sharded = dir.path() / "sharded";
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> command = args;
    command.insert(command.end(), extra.begin(), extra.end());
    return command;
  };
  ASSERT_EQ(runLeosim(with({"--out", whole.string(), "--threads", "2"}), dir.path() / "whole.log"), 0)
      << readFile(dir.path() / "whole.log");
  ASSERT_NO_FATAL_FAILURE(
      killAtEachThenFinish(with({"--out", sharded.string(), "--threads", "2", "--shard", "1/2"}), dir.path() / "shard1.log", shard1_kills));
  ASSERT_NO_FATAL_FAILURE(
      killAtEachThenFinish(with({"--out", sharded.string(), "--threads", "1", "--shard", "0/2"}), dir.path() / "shard0.log", shard0_kills));
  EXPECT_GE(expectSameFiles(sharded, whole), 10);
}

TEST(ShippedResume, ADefaultRunKilledAnywhereResumesToTheUninterruptedFilesWhateverTheThreads) {
  TempDir dir;
  const double end_s = fromEnvironment("LEOSIM_RESUME_END_S", 0.15), segment_s = fromEnvironment("LEOSIM_RESUME_SEGMENT_S", 0.05);
  // The default scenario as it ships, cut short, with every event format, the rendered frames
  // themselves (a frame that depends on where the run started shows there first), and windows small
  // enough for the detector to see a few.
  const fs::path scenario = dir.write(
      "cut.yaml", "extends: " + kDefaultScenario + "\nrun: {end_s: " + std::to_string(end_s) + ", segment_s: " + std::to_string(segment_s) +
                      ", event_formats: [txt, npy, aedat4, bag], write_frames: true}\ndetect: {events_per_window: 1000}\n");
  const fs::path whole = dir.path() / "whole";
  ASSERT_EQ(runLeosim({"-q", "run", scenario.string(), "--out", whole.string(), "--threads", "2"}, dir.path() / "whole.log"), 0)
      << readFile(dir.path() / "whole.log");
  const auto summary = nlohmann::json::parse(readFile(whole / "summary.json"));
  const long frames = summary["render"]["frames"].get<long>();
  ASSERT_GE(frames, 6);
  ASSERT_GE(summary["detection"]["windows"].get<long>(), 2) << summary["detection"].dump();

  // Killed on every checkpoint, the last one included (its outputs not yet written), on one thread
  // where the whole run had two, and resumed on two. A kill after more checkpoints than the run
  // makes lets it finish, uninterrupted on one thread: the end of the list, and the same files again.
  std::vector<std::string> run = {"-q", "run", scenario.string(), "--out", "", "--threads", "1"};
  long segments = 0;
  for (long k = 1;; ++k) {
    SCOPED_TRACE("killed on checkpoint " + std::to_string(k));
    const fs::path out = dir.path() / fmt::format("checkpoint_{}", k), log = dir.path() / "checkpoint.log";
    std::vector<std::string> command = run;
    command[4] = out.string();
    const int code = runLeosim(command, log, {killAfterSegments(k)});
    if (code == 0) {
      EXPECT_GE(expectSameFiles(out, whole), 30) << "one thread gave other files than two";
      break;
    }
    ASSERT_EQ(code, -SIGKILL) << readFile(log);
    ASSERT_TRUE(fs::exists(out / ".resume" / fmt::format("{:04d}", k - 1) / "state.bin"));
    segments = k;
    command[6] = "2";
    ASSERT_EQ(runLeosim(command, log), 0) << readFile(log);
    EXPECT_GE(expectSameFiles(out, whole), 30);
    const std::string resumed = readFile(out / "summary.json");
    EXPECT_NE(resumed.find("\"resumed_after_segments\": " + std::to_string(k)), std::string::npos) << resumed;
    fs::remove_all(out);
  }
  EXPECT_GE(segments, 3) << "the case is too short to stop between segments";
  // Inside segments, early and late, and twice in a row (on a checkpoint, then inside a segment
  // that the first resume renders).
  expectEachInterruptionEndsAsTheWhole(dir, {"-q", "run", scenario.string()}, whole,
                                       {{"inside_early", {killAfterFrames(2)}},
                                        {"inside_late", {killAfterFrames(frames - 1)}},
                                        {"twice", {killAfterSegments(1), killAfterFrames(3)}}},
                                       30);
}

TEST(ShippedResume, AKilledDatasetShardResumesToTheBytesOfAnUninterruptedBuild) {
  TempDir dir;
  // Two short sequences of the default scenario at its quality, in 50 ms segments.
  const fs::path config = dir.write("dataset.yaml",
                                    "dataset:\n  events_per_window: 2000\n  held_out: none\n  sequences:\n"
                                    "    - {name: early, scenario: " +
                                        kDefaultScenario +
                                        ", start_s: 0.0, end_s: 0.15, segment_s: 0.05}\n"
                                        "    - {name: late, scenario: " +
                                        kDefaultScenario + ", start_s: 0.6, end_s: 0.75, segment_s: 0.05}\n");
  // Shard 1 inside its sequence; shard 0 on a checkpoint, and again inside.
  ASSERT_NO_FATAL_FAILURE(expectKilledShardsBuildTheWhole(dir, {"-q", "dataset", config.string()}, {killAfterFrames(3)},
                                                          {killAfterSegments(2), killAfterFrames(2)}));
  const fs::path whole = dir.path() / "whole";
  EXPECT_NE(readFile(whole / "samples.csv").find("late/"), std::string::npos) << readFile(whole / "samples.csv");
}

TEST(ShippedResume, AKilledBenchmarkResumesToTheBytesOfAnUninterruptedOne) {
  TempDir dir;
  // Two 0.1 s scenarios at the default's quality, with the port and without, scored by the
  // committed model.
  const std::string portless = dir.write("portless.yaml", "extends: " + kDefaultScenario + "\nmockup: {port: {present: false}}\n").string();
  const fs::path suite = dir.write("suite.yaml", "benchmark:\n  name: short\n  model: " + kSource +
                                                     "/assets/models/ring_filter.pt\n  scenarios:\n"
                                                     "    - {name: with_port, scenario: " +
                                                     kDefaultScenario +
                                                     ", start_s: 0.2, end_s: 0.3, segment_s: 0.05}\n"
                                                     "    - {name: without_port, scenario: " +
                                                     portless + ", start_s: 0.2, end_s: 0.3, segment_s: 0.05}\n");
  // Built in two shards into one folder, each killed and started again: shard 1 inside its run,
  // shard 0 on its first checkpoint and then inside the segment after it.
  ASSERT_NO_FATAL_FAILURE(expectKilledShardsBuildTheWhole(dir, {"-q", "benchmark", "detection", suite.string()}, {killAfterFrames(3)},
                                                          {killAfterSegments(1), killAfterFrames(1)}));
  const fs::path whole = dir.path() / "whole";
  EXPECT_NE(readFile(whole / "benchmark.md").find("| **pooled** |"), std::string::npos) << readFile(whole / "benchmark.md");
}

TEST(ShippedResume, AKilledLightingStudyShardResumesToTheBytesOfAnUninterruptedOne) {
  TempDir dir;
  // Two sun directions over 0.1 s of the default scenario at its quality, in 50 ms segments.
  const fs::path config = dir.write("study.yaml", "study:\n  scenario: " + kDefaultScenario +
                                                      "\n  run: {start_s: 0.0, end_s: 0.1, segment_s: 0.05}\n"
                                                      "  sun_azimuth_deg: [90, 180]\n  sun_elevation_deg: [30]\n");
  // Shard 1 on its first checkpoint, shard 0 inside its run.
  expectKilledShardsBuildTheWhole(dir, {"-q", "study", "lighting", config.string()}, {killAfterSegments(1)}, {killAfterFrames(2)});
}

}  // namespace
