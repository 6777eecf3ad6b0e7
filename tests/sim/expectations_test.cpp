#include "leo/sim/run/expectations.h"

#include <gtest/gtest.h>

#include "leo/core/error.h"
#include "temp_dir.h"

namespace leo::sim {
namespace {
using leo::testing::TempDir;

const nlohmann::json kSummary = {{"detection", {{"rate_visible", 0.97}, {"centre_error_px", {{"mean", 2.5}, {"max", nullptr}}}}}};

TEST(Expectations, PassAndFailByBoundsAndMissingKeysFail) {
  TempDir dir;
  const auto file = dir.write("e.yaml",
                              "expect:\n"
                              "  detection.rate_visible: {min: 0.95}\n"
                              "  detection.centre_error_px.mean: {max: 2.0}\n"
                              "  detection.centre_error_px.max: {max: 10}\n"
                              "  detection.nothing_here: {min: 0, max: 1}\n");
  const auto results = checkExpectations(kSummary, loadExpectations(file));
  ASSERT_EQ(results.size(), 4u);
  EXPECT_TRUE(results[0].passed);
  EXPECT_EQ(results[0].describe(), "PASS detection.rate_visible = 0.97 (min 0.95)");
  EXPECT_FALSE(results[1].passed);
  EXPECT_EQ(results[1].describe(), "FAIL detection.centre_error_px.mean = 2.5 (max 2)");
  EXPECT_FALSE(results[2].passed);  // null: the detector found nothing to measure
  EXPECT_EQ(results[3].describe(), "FAIL detection.nothing_here = missing (min 0, max 1)");
}

TEST(Expectations, MalformedFilesNameTheLine) {
  TempDir dir;
  auto message = [&](const std::string& text) {
    const auto f = dir.write("bad.yaml", text);
    try {
      loadExpectations(f);
    } catch (const InputError& e) {
      return std::string(e.what()).substr(f.string().size());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("expect:\n  detection.rate_visible: {mni: 0.9}\n"),
            ":2:28: key 'expect.detection.rate_visible.mni': unknown key (expected one of: max min)");
  EXPECT_EQ(message("expect:\n  detection.rate_visible: {}\n"),
            ":2:27: key 'expect.detection.rate_visible.min': expected a bound: min, max or both, got nothing (the key is missing)");
  EXPECT_EQ(message("expect:\n  a.b: {min: 2, max: 1}\n"), ":2:22: key 'expect.a.b.max': expected a number >= min = 2, got 1");
  EXPECT_EQ(message("thresholds: {}\n"), ":1:1: expected a map 'expect:' of summary keys with {min, max} bounds");
}

}  // namespace
}  // namespace leo::sim
