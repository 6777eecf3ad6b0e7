#include "leo/core/progress.h"

#include <gtest/gtest.h>

namespace leo {
namespace {

TEST(Progress, LineShowsFractionRateAndEta) {
  const std::string line = Progress::formatLine("render", 50, 200, "frames", 10.0);
  EXPECT_NE(line.find(" 25% 50/200 frames"), std::string::npos) << line;
  EXPECT_NE(line.find("5.0 frames/s"), std::string::npos) << line;
  EXPECT_NE(line.find("ETA 0:30"), std::string::npos) << line;  // 150 left at 5/s
}

TEST(Progress, UnknownRateHasNoEta) { EXPECT_NE(Progress::formatLine("x", 0, 10, "items", 0.0).find("ETA --:--"), std::string::npos); }

TEST(Progress, DurationsFormatAsClock) {
  EXPECT_EQ(formatDuration(59.4), "0:59");
  EXPECT_EQ(formatDuration(3725.0), "1:02:05");
  EXPECT_EQ(formatDuration(-1.0), "--:--");
}

TEST(Progress, DisabledBarPrintsNothing) {
  ::testing::internal::CaptureStderr();
  {
    Progress p("quiet", 10, "items", false);
    for (int i = 0; i < 10; ++i) p.advance();
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace leo
