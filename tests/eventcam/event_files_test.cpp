#include "leo/eventcam/io/event_files.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "leo/core/error.h"
#include "leo/core/rng.h"
#include "temp_dir.h"

namespace leo::eventcam {
namespace {
using leo::testing::TempDir;

// 10^6 sorted events on microsecond ticks (what t_us formats can hold exactly).
EventStream millionEvents(bool with_labels) {
  EventStream ev(1'000'000);
  RandomSequence rng(8, RngStream::kTest);
  std::int64_t t_us = 0;
  for (auto& e : ev) {
    t_us += static_cast<std::int64_t>(rng.uniformInt(40));
    e.t_ns = t_us * 1000;
    e.x = static_cast<std::uint16_t>(rng.uniformInt(346));
    e.y = static_cast<std::uint16_t>(rng.uniformInt(260));
    e.polarity = rng.uniform() < 0.5 ? 1 : -1;
    e.label = with_labels ? static_cast<EventLabel>(rng.uniformInt(4)) : EventLabel::kSignal;
  }
  return ev;
}

TEST(EventFiles, EveryFormatRoundTripsAMillionEventsExactly) {
  TempDir dir;
  for (const char* name : {"e.h5", "e.txt", "e.npy", "e.aedat4", "e.bag"}) {
    const bool labels = std::string(name) == "e.npy" || std::string(name) == "e.h5";
    const EventStream ev = millionEvents(labels);
    const auto path = dir.path() / name;
    writeEvents(path, ev, {346, 260});
    EventFileInfo info{0, 0};
    const EventStream back = readEvents(path, &info);
    ASSERT_EQ(back.size(), ev.size()) << name;
    EXPECT_TRUE(back == ev) << name;
    if (!labels) {
      EXPECT_EQ(info.width, 346) << name;
      EXPECT_EQ(info.height, 260) << name;
    }
  }
}

TEST(EventFiles, NpyKeepsNanosecondsAndTextRoundsToMicroseconds) {
  TempDir dir;
  const EventStream ev{{1'234'567'891, 3, 4, 1, EventLabel::kShot}, {1'234'568'499, 5, 6, -1, EventLabel::kLeak}};
  writeEvents(dir.path() / "a.npy", ev, {});
  EXPECT_TRUE(readEvents(dir.path() / "a.npy") == ev);
  writeEvents(dir.path() / "a.txt", ev, {});
  const EventStream text = readEvents(dir.path() / "a.txt");
  EXPECT_EQ(text[0].t_ns, 1'234'568'000);
  EXPECT_EQ(text[1].t_ns, 1'234'568'000);
  EXPECT_EQ(leo::testing::readFile(dir.path() / "a.txt").substr(leo::testing::readFile(dir.path() / "a.txt").find('\n') + 1),
            "1.234568 3 4 1\n1.234568 5 6 0\n");
}

TEST(EventFiles, TruncatedOrCorruptFilesFailClearly) {
  TempDir dir;
  const EventStream ev = millionEvents(false);
  EventStream small(ev.begin(), ev.begin() + 1000);
  for (const char* name : {"t.h5", "t.npy", "t.aedat4", "t.bag"}) {
    const auto path = dir.path() / name;
    writeEvents(path, small, {});
    const std::string bytes = leo::testing::readFile(path);
    const auto cut = dir.write(std::string("cut_") + name, bytes.substr(0, bytes.size() * 2 / 3));
    EXPECT_THROW(readEvents(cut), InputError) << name;
    const auto junk = dir.write(std::string("junk_") + name, "definitely not events");
    EXPECT_THROW(readEvents(junk), InputError) << name;
  }
  const auto bad = dir.write("bad.txt", "# header\n0.000001 1 2 1\n0.5 1 2 1\n");
  try {
    readEvents(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), bad.string() + ":3: expected 't_s x y p' with t in seconds (6 decimals), p 0 or 1, got '0.5 1 2 1'");
  }
  try {
    readEvents(dir.path() / "x.aedat");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "x.aedat").string() + ": no such event file");
  }
  EXPECT_THROW(eventFormatForPath("x.aedat"), InputError);
}

TEST(EventFiles, Aedat4KeepsTheTrueSensorSizeAndNamesWhatIsWrong) {
  TempDir dir;
  const EventStream ev{{1'000, 345, 259, 1, EventLabel::kSignal}, {2'000, 0, 0, -1, EventLabel::kSignal}};
  const auto path = dir.path() / "a.aedat4";
  writeEvents(path, ev, {346, 260});
  EventFileInfo info{0, 0};
  EXPECT_TRUE(readEvents(path, &info) == ev);
  EXPECT_EQ(info.width, 346);
  EXPECT_EQ(info.height, 260);
  const std::string bytes = leo::testing::readFile(path);
  EXPECT_EQ(bytes.substr(0, 14), "#!AER-DAT4.0\r\n");
  EXPECT_NE(bytes.find("<attr key=\"sizeX\" type=\"int\">346</attr>"), std::string::npos);
  const auto junk = dir.write("junk.aedat4", "#!AER-DAT3.1\r\nnot this version");
  try {
    readEvents(junk);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), junk.string() + ": not an AEDAT4 file (expected the magic '#!AER-DAT4.0')");
  }
  // The last packet's body cut short.
  const auto cut = dir.write("cut.aedat4", bytes.substr(0, bytes.size() - 5));
  try {
    readEvents(cut);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.aedat4: packet 0 at byte"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated packet"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace leo::eventcam
