#include <gtest/gtest.h>

#include <cmath>

#include "leo/core/error.h"
#include "leo/eventcam/dvs_presets.h"

namespace leo::eventcam {
namespace {

TEST(DvsPresets, V2eSetsOverrideNoiseAndKeepTheRest) {
  DvsOptions mine;
  mine.dark_current_fa = 3.0;
  mine.hot_pixel_fraction = 0.01;
  const DvsOptions clean = withDvsPreset(mine, "v2e-clean");
  EXPECT_EQ(clean.threshold_sigma, 0.02);
  EXPECT_FALSE(clean.lowpass);
  EXPECT_EQ(clean.shot_noise_rate_hz, 0.0);
  EXPECT_EQ(clean.leak_rate_hz, 0.0);
  EXPECT_EQ(clean.refractory_s, 0.0);
  EXPECT_EQ(clean.dark_current_fa, 3.0);  // not v2e's to set
  const DvsOptions noisy = withDvsPreset(mine, "v2e-noisy");
  EXPECT_EQ(noisy.threshold_sigma, 0.05);
  EXPECT_TRUE(noisy.lowpass);
  EXPECT_EQ(noisy.cutoff_hz, 30.0);
  EXPECT_EQ(noisy.shot_noise_rate_hz, 5.0);
  EXPECT_EQ(noisy.leak_rate_hz, 0.1);
  EXPECT_NEAR(noisy.leak_rate_sigma, 0.2303, 1e-4);  // 0.1 decades
  EXPECT_EQ(noisy.hot_pixel_fraction, 0.01);
  noisy.check();
  clean.check();
  try {
    withDvsPreset(mine, "v2e-loud");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "DVS preset: expected one of v2e-clean, v2e-noisy, got 'v2e-loud'");
  }
}

}  // namespace
}  // namespace leo::eventcam
