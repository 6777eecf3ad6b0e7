// The emulator measured as a camera (dvs_characterisation.h) against the models it states.
#include "leo/eventcam/dvs_characterisation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <memory>
#include <numeric>
#include <sstream>

#include "chi_square.h"

namespace leo::eventcam {
namespace {

using leo::testing::chiSquareTail;

DvsOptions noisySensor() {
  DvsOptions o;
  o.leak_rate_hz = 0.2;
  o.shot_noise_rate_hz = 10.0;
  o.refractory_s = 50e-6;
  o.threads = 1;
  return o;
}

TEST(DvsCharacterisation, BandwidthIsTheStatedCutoff) {
  const DvsOptions o = noisySensor();
  for (const double lux : {0.01, 0.1, 10.0, 161.0, 1000.0, 10000.0})
    EXPECT_NEAR(measurePhotoreceptorBandwidthHz(o, lux) / lowpassCutoffHz(lux, o), 1.0, 0.01) << lux << " lux";
}

// Shot-noise counts per group of pixels are Poisson with the stated rate (a chi-square over 64
// groups at each light), the leak rate is the stated one, on 10⁶ pixel-seconds over five decades.
TEST(DvsCharacterisation, BackgroundActivityFollowsTheStatedModel) {
  const DvsOptions o = noisySensor();
  StillLight still;
  still.duration_s = 50.0;  // 64 × 64 pixels: 2 × 10⁵ pixel-seconds a light
  double pixel_seconds = 0.0;
  for (const double lux : {0.01, 1.0, 100.0, 1000.0, 10000.0}) {
    const BackgroundActivity a = measureBackgroundActivity(o, lux, still);
    pixel_seconds += a.pixel_seconds;
    const double expected = shotNoiseRateHz(lux, o) * a.pixel_seconds / still.groups;
    double chi2 = 0.0;
    for (const auto n : a.shot_events_per_group)
      chi2 += (static_cast<double>(n) - expected) * (static_cast<double>(n) - expected) / expected;
    EXPECT_GT(chiSquareTail(chi2, still.groups), 1e-3) << lux << " lux: chi2 " << chi2;
    EXPECT_NEAR(static_cast<double>(a.leak_events) / a.pixel_seconds / modelLeakRateHz(o), 1.0, 0.02) << lux << " lux";
    EXPECT_EQ(a.other_events + a.hot_events, 0u) << lux << " lux";
    EXPECT_NEAR(a.rateHz() / modelBackgroundRateHz(o, lux), 1.0, 0.02) << lux << " lux";
  }
  EXPECT_GE(pixel_seconds, 1e6);
}

// Each pixel's latency after a step is the first-order photoreceptor's time to its own threshold
// plus the fixed latency, and what is left is the stated jitter.
TEST(DvsCharacterisation, StepLatencyIsThePhotoreceptorsPlusLatencyAndJitter) {
  DvsOptions o = noisySensor();
  o.leak_rate_hz = o.shot_noise_rate_hz = 0.0;  // the reference at rest on the output: the latency alone
  o.latency_s = 200e-6, o.jitter_s = 50e-6;
  for (const double lux : {10.0, 1000.0}) {
    const LightStep step;
    const StepResponse r = measureStep(o, lux, 1.0, step);
    ASSERT_EQ(r.fired, r.pixels) << lux << " lux";
    DvsOptions sized = o;
    sized.width = step.width, sized.height = step.height;
    const DvsEmulator thresholds(sized);
    const double log_step = photoreceptorLog(2.0 * lux, o.darkIlluminanceLux()) - photoreceptorLog(lux, o.darkIlluminanceLux());
    const double tau_s = 1.0 / (2.0 * M_PI * lowpassCutoffHz(2.0 * lux, o));
    std::vector<double> residual_s;
    for (int y = 0, i = 0; y < step.height; ++y)
      for (int x = 0; x < step.width; ++x, ++i)
        residual_s.push_back(r.latencies_s[static_cast<std::size_t>(i)] - o.latency_s +
                             tau_s * std::log(1.0 - thresholds.thresholdOn(x, y) / log_step));
    const double n = static_cast<double>(residual_s.size());
    const double mean = std::accumulate(residual_s.begin(), residual_s.end(), 0.0) / n;
    double ss = 0.0;
    for (const double v : residual_s) ss += (v - mean) * (v - mean);
    const double sigma = std::sqrt(ss / (n - 1.0));
    EXPECT_LT(std::abs(mean), 4.0 * o.jitter_s / std::sqrt(n)) << lux << " lux";
    EXPECT_NEAR(sigma / o.jitter_s, 1.0, 0.08) << lux << " lux";
    EXPECT_NEAR(r.median_s / modelStepLatencyS(o, lux, 1.0), 1.0, 0.05) << lux << " lux";
  }
}

// The S-curve: the share of pixels that fire after a step is the share whose threshold it exceeds.
TEST(DvsCharacterisation, EventProbabilityFollowsTheThresholdMismatch) {
  DvsOptions o = noisySensor();
  o.leak_rate_hz = o.shot_noise_rate_hz = 0.0;
  LightStep step;
  step.window_s = 0.2;
  for (const double contrast : {0.15, 0.2, 0.22, 0.25, 0.3}) {
    const StepResponse r = measureStep(o, 1000.0, contrast, step);
    const double p = modelEventProbability(o, contrast);
    EXPECT_NEAR(r.probability(), p, 4.0 * std::sqrt(p * (1.0 - p) / r.pixels) + 1e-3) << contrast;
  }
}

// With a leak the S-curve softens: a pixel at rest sits anywhere in its leak cycle, so a step fires
// it from the share of the cycle within the step of the threshold (the window adds 1 % of a cycle).
TEST(DvsCharacterisation, EventProbabilityWithALeakIsTheShareOfItsCycleTheStepReaches) {
  DvsOptions o = noisySensor();
  o.shot_noise_rate_hz = 0.0;
  for (const double contrast : {0.05, 0.1, 0.15, 0.2, 0.25}) {
    const StepResponse r = measureStep(o, 1000.0, contrast, {});
    const double p = modelEventProbability(o, contrast);
    EXPECT_NEAR(r.probability(), p, 4.0 * std::sqrt(p * (1.0 - p) / r.pixels) + 0.015) << contrast;
  }
}

// Jitter moves events across frame boundaries: what takeEvents hands over is still in time order,
// the events held back come with a resumed state, and none is lost (the crossings are jitter's to
// move, not to add or drop).
TEST(DvsCharacterisation, JitteredEventsLeaveInTimeOrderWhateverTheFramesAndResume) {
  DvsOptions o = noisySensor();
  o.width = o.height = 16;
  o.jitter_s = 50e-6, o.latency_s = 20e-6;
  o.lowpass = false;  // every step of the light fires at once, in the frame it falls in
  DvsOptions still = o;
  still.jitter_s = 0.0;
  auto flicker = [&](int k) {  // 100 µs frames, the light doubling or halving every fifth: 3 events a pixel each time
    return std::vector<float>(static_cast<std::size_t>(o.width * o.height), static_cast<float>((k / 5) % 2 ? 200.0 : 100.0));
  };
  auto run = [&](const DvsOptions& options, int frames, bool resume_half_way) {
    auto dvs = std::make_unique<DvsEmulator>(options);
    EventStream all;
    for (int k = 0; k < frames; ++k) {
      if (resume_half_way && k == frames / 2) {
        std::stringstream state;
        dvs->writeState(state);
        dvs = std::make_unique<DvsEmulator>(options);
        dvs->readState(state, "state");
      }
      dvs->addFrame(flicker(k), 100'000LL * k);
      const EventStream batch = dvs->takeEvents();
      all.insert(all.end(), batch.begin(), batch.end());
    }
    const EventStream held = dvs->flushEvents();
    all.insert(all.end(), held.begin(), held.end());
    return all;
  };
  const EventStream jittered = run(o, 400, false);
  ASSERT_GT(jittered.size(), 1000u);
  EXPECT_TRUE(std::is_sorted(jittered.begin(), jittered.end(), [](const Event& a, const Event& b) { return a.t_ns < b.t_ns; }));
  EXPECT_EQ(jittered.size(), run(still, 400, false).size());
  const EventStream resumed = run(o, 400, true);
  ASSERT_EQ(resumed.size(), jittered.size());
  for (std::size_t i = 0; i < resumed.size(); ++i)
    ASSERT_TRUE(resumed[i].t_ns == jittered[i].t_ns && resumed[i].x == jittered[i].x && resumed[i].polarity == jittered[i].polarity) << i;
}

TEST(DvsCharacterisation, SameEventsForOneAndTwoThreads) {
  DvsOptions one = noisySensor(), two = noisySensor();
  one.threads = 1, two.threads = 2;
  StillLight still;
  still.duration_s = 2.0;
  const BackgroundActivity a = measureBackgroundActivity(one, 1.0, still), b = measureBackgroundActivity(two, 1.0, still);
  EXPECT_EQ(a.shot_events_per_group, b.shot_events_per_group);
  EXPECT_EQ(a.leak_events, b.leak_events);
  EXPECT_EQ(measureStep(one, 100.0, 1.0, {}).latencies_s, measureStep(two, 100.0, 1.0, {}).latencies_s);
}

}  // namespace
}  // namespace leo::eventcam
