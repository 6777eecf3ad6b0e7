// A run's ROS bag as the bench's tools see it: ROS's Python reader (python3-rosbag) finds the run's
// events on /dvs/events, the same as the run's other event files, and `leosim detect` on the bag
// finds what the run's own detection found.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "leo/eventcam/io/event_files.h"
#include "leosim_process.h"
#include "system_python.h"
#include "temp_dir.h"

namespace {
namespace fs = std::filesystem;
using leo::testing::readFile;
using leo::testing::runLeosim;
using leo::testing::TempDir;

TEST(RosBagCli, ARunsBagIsWhatPythonReadsAndWhatTheRunDetected) {
  TempDir dir;
  const std::string src = LEOSIM_SOURCE_DIR;
  const fs::path scenario =
      dir.write("short.yaml", "extends: [" + src + "/configs/scenarios/default.yaml, " + src +
                                  "/configs/presets/quality/legacy_4spp.yaml]\n"
                                  "run: {end_s: 0.3, samples_per_pixel: 1, max_depth: 2, event_formats: [txt, npy, bag]}\n"
                                  "detect: {events_per_window: 3000}\n");
  const fs::path out = dir.path() / "run";
  ASSERT_EQ(runLeosim({"-q", "run", scenario.string(), "--out", out.string()}, dir.path() / "run.log"), 0)
      << readFile(dir.path() / "run.log");

  // Python's reader, to the microsecond as events.txt writes them (rounded), and leosim's own, exact.
  const std::string python = leo::testing::runSystemPython(dir, R"(
import sys, rosbag
with rosbag.Bag(sys.argv[1]) as bag:
    for _, msg, _ in bag.read_messages(topics=["/dvs/events"]):
        for e in msg.events:
            print("%.6f %d %d %d" % ((e.ts.to_nsec() + 500) // 1000 / 1e6, e.x, e.y, 1 if e.polarity else 0))
)",
                                                           (out / "events.bag").string());
  const std::string text = readFile(out / "events.txt");
  const std::string body = text.substr(text.find('\n') + 1);
  ASSERT_GT(body.size(), 1000u);
  EXPECT_TRUE(python == body) << "python3-rosbag's events differ from events.txt: " << python.substr(0, 300) << " against "
                              << body.substr(0, 300);
  const leo::eventcam::EventStream bag = leo::eventcam::readEvents(out / "events.bag"), npy = leo::eventcam::readEvents(out / "events.npy");
  ASSERT_EQ(bag.size(), npy.size());
  for (size_t i = 0; i < bag.size(); ++i) {
    ASSERT_EQ(bag[i].t_ns, npy[i].t_ns) << i;
    ASSERT_EQ(bag[i].x, npy[i].x) << i;
    ASSERT_EQ(bag[i].y, npy[i].y) << i;
    ASSERT_EQ(bag[i].polarity, npy[i].polarity) << i;
  }

  // The bag keeps the events' nanoseconds, so its windows are the run's own, to the byte.
  const fs::path detections = dir.path() / "from_bag.csv";
  ASSERT_EQ(
      runLeosim({"-q", "detect", "--events", (out / "events.bag").string(), "--scenario", scenario.string(), "--out", detections.string()},
                dir.path() / "detect.log"),
      0)
      << readFile(dir.path() / "detect.log");
  const std::string found = readFile(detections);
  EXPECT_GT(std::count(found.begin(), found.end(), '\n'), 2) << found;
  EXPECT_TRUE(found == readFile(out / "detections.csv")) << found.substr(0, 400);
}

}  // namespace
