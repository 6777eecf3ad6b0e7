// Seconds and nanoseconds meet in one header (leo/core/time.h): a conversion written out as a
// literal elsewhere is how a unit slips (1e-9 for 1e9, or a rounding that differs from the rest).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "leo/core/time.h"

namespace {
namespace fs = std::filesystem;

TEST(TimeUnits, ConversionsRoundToTheNearestNanosecond) {
  EXPECT_EQ(leo::secondsToNs(2.005), 2'005'000'000);
  EXPECT_EQ(leo::secondsToNs(0.1 + 0.2), 300'000'000);
  EXPECT_EQ(leo::secondsToNs(-1.5e-9), -2);  // half away from zero, as llround
  EXPECT_DOUBLE_EQ(leo::nsToSeconds(1'500'000'000), 1.5);
}

// Each line of the module folders' (or the tests') sources with code matching `pattern`, comments
// and string literals left out; time.h itself is the one place allowed.
std::string linesMatching(const std::vector<const char*>& folders, const std::regex& pattern, bool constexpr_allowed) {
  const std::regex strings(R"("([^"\\]|\\.)*")");
  std::string found;
  for (const char* folder : folders)
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(LEOSIM_SOURCE_DIR) / folder)) {
      const auto ext = entry.path().extension();
      if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".h") || entry.path().filename() == "time.h") continue;
      if (entry.path().filename() == "time_units_test.cpp") continue;  // its patterns are examples
      std::ifstream in(entry.path());
      std::string line;
      for (int n = 1; std::getline(in, line); ++n) {
        const auto comment = line.find("//");
        const std::string code = std::regex_replace(comment == std::string::npos ? line : line.substr(0, comment), strings, "\"\"");
        if (!std::regex_search(code, pattern) || (constexpr_allowed && code.find("constexpr") != std::string::npos)) continue;
        found += fs::relative(entry.path(), LEOSIM_SOURCE_DIR).string() + ":" + std::to_string(n) + ": " + line + "\n";
      }
    }
  return found;
}

const std::vector<const char*> kModules{"core", "render", "eventcam", "detect", "sim", "tools"};

// In the modules no 1e9 or 1e-9 is written outside time.h, but as the value of a named constexpr
// whose name says what it is (a tolerance, a bound: `kSameJointsRad`), so that every one left is
// visibly not a unit.
TEST(TimeUnits, NoBareSecondNanosecondLiteralInTheModules) {
  const std::regex literal(R"(\b1e-?9\b)");
  EXPECT_EQ(linesMatching(kModules, literal, true), "")
      << "use leo::kNsPerSecond / kSecondsPerNs / secondsToNs (leo/core/time.h), or name the tolerance";
}

// Tests and benchmarks convert through time.h too: a product or quotient with 1e9 or 1e-9 (their
// tolerances, `EXPECT_NEAR(a, b, 1e-9)`, are not conversions).
TEST(TimeUnits, NoSecondNanosecondConversionInTheTests) {
  const std::regex conversion(R"([*/]\s*1e-?9\b|\b1e-?9\s*\*)");
  EXPECT_EQ(linesMatching(kModules, conversion, false) + linesMatching({"tests"}, conversion, false), "")
      << "use leo::kNsPerSecond / kSecondsPerNs / secondsToNs / nsToSeconds (leo/core/time.h)";
}

}  // namespace
