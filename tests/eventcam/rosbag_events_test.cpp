// ROS bags against ROS's own Python reader and writer (Debian's python3-rosbag, an implementation
// independent of the C++ bag library leosim writes with): a bag leosim writes is what rosbag reads,
// with the DAVIS driver's message type and MD5 sum, and a bag written in Python the way the driver
// batches its events reads back as the same events.
#include <gtest/gtest.h>

#include <string>

#include "leo/core/error.h"
#include "leo/eventcam/io/event_files.h"
#include "option_error.h"
#include "system_python.h"
#include "temp_dir.h"

namespace leo::eventcam {
namespace {
using leo::testing::TempDir;

// The DAVIS ROS driver's dvs_msgs/EventArray, as every ROS tool knows it by.
constexpr const char* kDriverEventArrayMd5 = "5e8beee5a6c107e504c2e78903c224b8";

EventStream someEvents() {
  EventStream ev;
  for (int i = 0; i < 5000; ++i)
    ev.push_back({static_cast<std::int64_t>(i) * 37'123 + (i % 7), static_cast<std::uint16_t>(i % 346),
                  static_cast<std::uint16_t>((i * 7) % 260), static_cast<std::int8_t>(i % 3 ? 1 : -1), EventLabel::kSignal});
  return ev;
}

TEST(RosBagEvents, PythonRosbagReadsTheDriversTypeAndTheSameEvents) {
  TempDir dir;
  const EventStream ev = someEvents();
  const auto bag = dir.path() / "e.bag";
  writeEvents(bag, ev, {346, 260});
  const std::string out = leo::testing::runSystemPython(dir, R"(
import sys, rosbag
with rosbag.Bag(sys.argv[1]) as bag:
    info = bag.get_type_and_topic_info()
    for topic, t in sorted(info.topics.items()):
        print("topic", topic, t.msg_type, t.message_count)
    print("md5", info.msg_types["dvs_msgs/EventArray"])
    for _, msg, t in bag.read_messages(topics=["/dvs/events"]):
        assert t == msg.header.stamp or t.to_nsec() == 1, (t, msg.header.stamp)
        assert msg.header.stamp == msg.events[-1].ts
        for e in msg.events:
            print(e.ts.to_nsec(), e.x, e.y, 1 if e.polarity else 0, msg.width, msg.height)
)",
                                                        bag.string());
  // 5000 events over 0.186 s in 1/30 s slices: 6 messages.
  EXPECT_NE(out.find("topic /dvs/events dvs_msgs/EventArray 6\n"), std::string::npos) << out.substr(0, 300);
  EXPECT_NE(out.find(std::string("md5 ") + kDriverEventArrayMd5 + "\n"), std::string::npos) << out.substr(0, 300);
  std::string expected;
  for (const Event& e : ev)
    expected +=
        std::to_string(e.t_ns) + " " + std::to_string(e.x) + " " + std::to_string(e.y) + " " + (e.polarity > 0 ? "1" : "0") + " 346 260\n";
  EXPECT_TRUE(out.find(expected) != std::string::npos) << out.substr(0, 500);
}

TEST(RosBagEvents, ABagWrittenInPythonAsTheDriverBatchesReadsBack) {
  TempDir dir;
  const auto bag = dir.path() / "driver.bag";
  // Arrays of 100 events, stamped with their last, at UNIX-epoch times, with the definition text
  // the driver's package ships (comments and all): leosim reads by type and MD5, not by text.
  leo::testing::runSystemPython(dir, R"(
import sys, rosbag, genpy, genpy.dynamic
definition = """# This message contains an array of events
# (0, 0) is at top-left corner of image
#

Header header

uint32 height         # image height, that is, number of rows
uint32 width          # image width, that is, number of columns

# an array of events
Event[] events

================================================================================
MSG: std_msgs/Header
uint32 seq
time stamp
string frame_id

================================================================================
MSG: dvs_msgs/Event
# A DVS event
uint16 x
uint16 y
time ts
bool polarity
"""
types = genpy.dynamic.generate_dynamic("dvs_msgs/EventArray", definition)
EventArray, Event = types["dvs_msgs/EventArray"], types["dvs_msgs/Event"]
assert EventArray._md5sum == "5e8beee5a6c107e504c2e78903c224b8", EventArray._md5sum
with rosbag.Bag(sys.argv[1], "w") as bag:
    for k in range(20):
        msg = EventArray(height=260, width=346)
        msg.header.seq = k
        for i in range(100):
            n = 100 * k + i
            msg.events.append(Event(x=n % 346, y=n % 260, ts=genpy.Time(1700000000, 1000 * n), polarity=bool(n % 2)))
        msg.header.stamp = msg.events[-1].ts
        bag.write("/dvs/events", msg, msg.header.stamp)
)",
                                bag.string());
  EventFileInfo info{0, 0};
  const EventStream ev = readEvents(bag, &info);
  ASSERT_EQ(ev.size(), 2000u);
  EXPECT_EQ(info.width, 346);
  EXPECT_EQ(info.height, 260);
  for (int n = 0; n < 2000; ++n) {
    EXPECT_EQ(ev[static_cast<size_t>(n)].t_ns, 1'700'000'000'000'000'000LL + 1000LL * n) << n;
    EXPECT_EQ(ev[static_cast<size_t>(n)].x, n % 346) << n;
    EXPECT_EQ(ev[static_cast<size_t>(n)].polarity, n % 2 ? 1 : -1) << n;
  }
}

TEST(RosBagEvents, AMissingTopicOrAnotherTypeIsNamed) {
  TempDir dir;
  const auto bag = dir.path() / "other.bag";
  leo::testing::runSystemPython(dir, R"(
import sys, rosbag, genpy.dynamic
types = genpy.dynamic.generate_dynamic("std_msgs/String", "string data\n")
with rosbag.Bag(sys.argv[1], "w") as bag:
    bag.write("/dvs/events", types["std_msgs/String"](data="not events"), genpy.Time(1, 0))
    bag.write("/chatter", types["std_msgs/String"](data="hello"), genpy.Time(1, 0))
)",
                                bag.string());
  EXPECT_EQ(leo::testing::inputErrorOf([&] { readEvents(bag); }),
            bag.string() +
                ": topic '/dvs/events' holds std_msgs/String [992ce8a1687cec8c8bd883ec73ca41d1]: expected dvs_msgs/EventArray [" +
                kDriverEventArrayMd5 + "]");
  EXPECT_EQ(leo::testing::inputErrorOf([&] { readEventsBag(bag, nullptr, "/davis/left/events"); }),
            bag.string() + ": no messages on topic '/davis/left/events' (expected dvs_msgs/EventArray events there)");
}

}  // namespace
}  // namespace leo::eventcam
