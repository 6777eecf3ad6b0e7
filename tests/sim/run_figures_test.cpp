#include "leo/sim/run/run_figures.h"

#include <gtest/gtest.h>

#include "leo/core/error.h"

namespace leo::sim {
namespace {

nlohmann::json summaryWithout() {
  return nlohmann::json::parse(R"({"simulated_s": 0.5, "render": {"frames": 120},
    "events": {"count": 4000, "rate_hz": 8000.0, "on_fraction": 0.6, "noise_fraction": 0.25},
    "timing": {"render_s": 3.0, "sensor_s": 0.5, "detect_s": 0.0, "total_s": 4.0},
    "detection": null, "saturation": null})");
}

TEST(RunFigures, ReadsARunWithoutModelOrAps) {
  const RunFigures f = runFigures(summaryWithout());
  EXPECT_EQ(f.frames, 120);
  EXPECT_EQ(f.events, 4000u);
  EXPECT_DOUBLE_EQ(f.event_rate_hz, 8000.0);
  EXPECT_DOUBLE_EQ(f.noise_fraction, 0.25);
  EXPECT_DOUBLE_EQ(f.render_s, 3.0);
  EXPECT_FALSE(f.detection);
  EXPECT_FALSE(f.saturation);
}

TEST(RunFigures, ReadsDetectionAndSaturationWithTheirEmptyValues) {
  nlohmann::json j = summaryWithout();
  j["detection"] = {{"windows", 10},
                    {"visible_windows", 0},
                    {"false_positives_visible", 0},
                    {"false_positives_not_visible", 2},
                    {"rate_visible", nullptr},
                    {"centre_error_px", {{"mean", nullptr}, {"max", nullptr}}}};
  j["saturation"] = {{"frames", 5}, {"rgb_roi_percent", nullptr}};
  RunFigures f = runFigures(j);
  ASSERT_TRUE(f.detection);
  EXPECT_EQ(f.detection->windows, 10);
  EXPECT_EQ(f.detection->false_positives, 2);
  EXPECT_FALSE(f.detection->rate_visible);
  EXPECT_FALSE(f.detection->centre_error_mean_px);
  ASSERT_TRUE(f.saturation);
  EXPECT_EQ(f.saturation->frames, 5);
  EXPECT_FALSE(f.saturation->roi_mean_percent);

  j["detection"]["rate_visible"] = 0.75;
  j["detection"]["centre_error_px"] = {{"mean", 1.5}, {"max", 4.0}};
  j["saturation"]["rgb_roi_percent"] = {{"mean", 30.0}, {"max", 31.0}};
  f = runFigures(j);
  EXPECT_DOUBLE_EQ(*f.detection->rate_visible, 0.75);
  EXPECT_DOUBLE_EQ(*f.detection->centre_error_max_px, 4.0);
  EXPECT_DOUBLE_EQ(*f.saturation->roi_max_percent, 31.0);
}

TEST(RunFigures, AMissingOrWrongKeyIsNamed) {
  nlohmann::json j = summaryWithout();
  j["events"].erase("rate_hz");
  try {
    runFigures(j);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "run summary: no key 'events.rate_hz'");
  }
  j = summaryWithout();
  j["timing"]["detect_s"] = "fast";
  try {
    runFigures(j);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "run summary: key 'timing.detect_s' is not a number");
  }
}

}  // namespace
}  // namespace leo::sim
