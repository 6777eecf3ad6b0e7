// Seconds and nanoseconds meet in one header (leo/core/time.h): a conversion written out as a
// literal elsewhere is how a unit slips (1e-9 for 1e9, or a rounding that differs from the rest).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "leo/core/time.h"

namespace {
namespace fs = std::filesystem;

TEST(TimeUnits, ConversionsRoundToTheNearestNanosecond) {
  EXPECT_EQ(leo::secondsToNs(2.005), 2'005'000'000);
  EXPECT_EQ(leo::secondsToNs(0.1 + 0.2), 300'000'000);
  EXPECT_EQ(leo::secondsToNs(-1.5e-9), -2);  // half away from zero, as llround
  EXPECT_DOUBLE_EQ(leo::nsToSeconds(1'500'000'000), 1.5);
}

TEST(TimeUnits, NoSecondNanosecondLiteralOutsideTheTimeHeader) {
  // A product or quotient with 1e9 or 1e-9; tolerances (x + 1e-9, max(1e-9, x)) are not conversions.
  const std::regex conversion(R"([*/]\s*1e-?9\b|\b1e-?9\s*\*)");
  std::string found;
  for (const char* module : {"core", "render", "eventcam", "detect", "sim", "tools"})
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(LEOSIM_SOURCE_DIR) / module)) {
      const auto ext = entry.path().extension();
      if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".h") || entry.path().filename() == "time.h") continue;
      std::ifstream in(entry.path());
      std::string line;
      for (int n = 1; std::getline(in, line); ++n) {
        const auto comment = line.find("//");
        if (std::regex_search(comment == std::string::npos ? line : line.substr(0, comment), conversion))
          found += fs::relative(entry.path(), LEOSIM_SOURCE_DIR).string() + ":" + std::to_string(n) + ": " + line + "\n";
      }
    }
  EXPECT_EQ(found, "") << "use leo::kNsPerSecond / kSecondsPerNs / secondsToNs (leo/core/time.h)";
}

}  // namespace
