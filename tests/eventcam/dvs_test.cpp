// The DVS model against analytic log-intensity inputs.
#include "leo/eventcam/dvs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "leo/core/error.h"
#include "leo/core/rng.h"
#include "leo/core/time.h"
#include "option_error.h"

namespace leo::eventcam {
namespace {

DvsOptions noiseless(int w, int h) {
  DvsOptions o;
  o.width = w, o.height = h;
  o.threshold_sigma = 0.0;
  o.refractory_s = 0.0;
  o.lowpass = false;
  o.leak_rate_hz = 0.0;
  o.shot_noise_rate_hz = 0.0;
  return o;
}

std::vector<float> uniform(const DvsOptions& o, double lux) {
  return std::vector<float>(static_cast<size_t>(o.width) * static_cast<size_t>(o.height), static_cast<float>(lux));
}

constexpr std::int64_t kSecond = 1'000'000'000;

TEST(Dvs, LogRampGivesExactlyFloorDeltaOverThetaEventsAtTheCrossings) {
  for (const double k : {3.1, -2.3}) {  // d(log E)/dt in 1/s: brightening, then darkening
    DvsOptions o = noiseless(1, 1);
    DvsEmulator dvs(o);
    const double e0 = 500.0, duration_s = 1.0;
    // Frames every 37 ms: crossings must not care where the frames fall.
    for (std::int64_t t = 0; t <= duration_s * kSecond; t += 37'000'000)
      dvs.addFrame(uniform(o, e0 * std::exp(k * static_cast<double>(t) * leo::kSecondsPerNs)), t);
    const std::int64_t t_end = 999'000'000;  // the last frame time (27 frames of 37 ms)
    const EventStream ev = dvs.takeEvents();
    const double delta = std::abs(k) * static_cast<double>(t_end) * leo::kSecondsPerNs;
    ASSERT_EQ(ev.size(), static_cast<size_t>(std::floor(delta / 0.2))) << "k = " << k;
    for (size_t n = 0; n < ev.size(); ++n) {
      const double t_expected_s = (static_cast<double>(n) + 1.0) * 0.2 / std::abs(k);
      EXPECT_NEAR(static_cast<double>(ev[n].t_ns) * leo::kSecondsPerNs, t_expected_s, 1e-6) << n;
      EXPECT_EQ(ev[n].polarity, k > 0 ? 1 : -1);
      EXPECT_EQ(ev[n].label, EventLabel::kSignal);
    }
  }
}

TEST(Dvs, LowpassStepResponseHasTheConfiguredTimeConstantAtTwoIlluminances) {
  for (const double e : {2000.0, 100.0}) {
    DvsOptions o = noiseless(1, 1);
    o.lowpass = true;
    o.threshold_on = o.threshold_off = 100.0;  // no events: only the photoreceptor is observed
    DvsEmulator dvs(o);
    const double tau = 1.0 / (2.0 * M_PI * lowpassCutoffHz(e, o));
    const double step = 0.01;  // a 1 % step keeps τ constant to 1 %
    dvs.addFrame(uniform(o, e), 0);
    dvs.addFrame(uniform(o, e * std::exp(step)), 10);  // a 10 ns step
    const auto t_tau = static_cast<std::int64_t>(tau * leo::kNsPerSecond);
    dvs.addFrame(uniform(o, e * std::exp(step)), 10 + t_tau);
    const double response = (dvs.filteredLog(0, 0) - std::log(e)) / step;
    EXPECT_NEAR(response, 1.0 - std::exp(-1.0), 0.005) << e << " lux, τ = " << tau;
  }
  DvsOptions o;
  EXPECT_NEAR(1.0 / (2 * M_PI * lowpassCutoffHz(5000.0, o)), 1.0 / (2 * M_PI * 300.0), 1e-12);
  EXPECT_NEAR(lowpassCutoffHz(100.0, o), 30.0, 1e-12);  // linear in illuminance below the reference
}

TEST(Dvs, SecondOrderLowpassFollowsTheCascadeStepResponse) {
  // Two equal stages: a unit step reaches 1 - (1 + t/τ) e^(-t/τ); frames at several times, each
  // a separate exact update, must land on the curve.
  const double e = 2000.0;
  DvsOptions o = noiseless(1, 1);
  o.lowpass = true;
  o.lowpass_order = 2;
  o.threshold_on = o.threshold_off = 100.0;
  DvsEmulator dvs(o);
  const double tau = 1.0 / (2.0 * M_PI * lowpassCutoffHz(e, o)), step = 0.01;
  dvs.addFrame(uniform(o, e), 0);
  dvs.addFrame(uniform(o, e * std::exp(step)), 10);
  for (double k : {0.5, 1.0, 2.0, 4.0}) {
    const std::int64_t t = 10 + static_cast<std::int64_t>(k * tau * leo::kNsPerSecond);
    dvs.addFrame(uniform(o, e * std::exp(step)), t);
    const double s = static_cast<double>(t - 10) * leo::kSecondsPerNs / tau;
    EXPECT_NEAR((dvs.filteredLog(0, 0) - std::log(e)) / step, 1.0 - (1.0 + s) * std::exp(-s), 0.003) << k;
  }
  o.lowpass_order = 3;
  EXPECT_THROW(o.check(), OptionError);
}

TEST(Dvs, NoTwoEventsOfAPixelCloserThanTheRefractoryPeriod) {
  DvsOptions o = noiseless(8, 8);
  o.refractory_s = 2e-3;
  DvsEmulator dvs(o);
  RandomSequence rng(3, RngStream::kTest);
  for (int f = 0; f <= 200; ++f) {
    std::vector<float> frame = uniform(o, 1.0);
    for (auto& v : frame) v = static_cast<float>(100.0 * std::exp(3.0 * std::sin(0.2 * f) + rng.uniform(-1.0, 1.0)));
    dvs.addFrame(frame, f * 1'000'000);  // 1 ms frames with ±1 log-unit flicker
  }
  const EventStream ev = dvs.takeEvents();
  ASSERT_GT(ev.size(), 1000u);
  std::map<int, std::int64_t> last;
  for (const Event& e : ev) {
    const int key = e.y * 8 + e.x;
    if (last.count(key)) {
      EXPECT_GE(e.t_ns - last[key], 2'000'000 - 1) << "pixel " << key;
    }
    last[key] = e.t_ns;
  }
}

TEST(Dvs, LeakAndShotRatesOnALongStaticSequenceMatchTheConfiguredHz) {
  DvsOptions o = noiseless(50, 40);
  o.leak_rate_hz = 1.0;
  o.leak_rate_sigma = 0.5;
  o.shot_noise_rate_hz = 2.0;
  o.refractory_s = 0.0;
  DvsEmulator dvs(o);
  const double e = o.referenceIlluminanceLux();  // shot rate is half its dark value here
  const int seconds = 100;
  for (int s = 0; s <= seconds; s += 10) dvs.addFrame(uniform(o, e), s * kSecond);
  std::map<EventLabel, double> count;
  for (const Event& ev : dvs.takeEvents()) count[ev.label] += 1;
  const double pixel_seconds = 50.0 * 40.0 * seconds;
  EXPECT_NEAR(count[EventLabel::kLeak] / pixel_seconds, 1.0, 0.1);
  EXPECT_NEAR(count[EventLabel::kShot] / pixel_seconds, shotNoiseRateHz(e, o), 0.1 * shotNoiseRateHz(e, o));
  EXPECT_NEAR(shotNoiseRateHz(e, o), 1.0, 1e-12);
  EXPECT_EQ(count[EventLabel::kSignal], 0.0);
}

TEST(Dvs, NoiseOnAStaticInputDoesNotDependOnTheFrameRate) {
  // Settled pixels on an unchanged input are skipped until their next leak crossing or scheduled
  // noise event; feeding the same 2 s at 1 kHz or at 10 Hz must give the same events.
  DvsOptions o = noiseless(80, 8);  // two whole 32-pixel blocks and a shorter one per row
  o.leak_rate_hz = 3.0;
  o.shot_noise_rate_hz = 2.0;
  o.hot_pixel_fraction = 0.02;
  o.hot_pixel_rate_hz = 50.0;
  o.refractory_s = 1e-3;
  auto run = [&](std::int64_t step_ns) {
    DvsEmulator dvs(o);
    for (std::int64_t t = 0; t <= 2 * kSecond; t += step_ns) dvs.addFrame(uniform(o, 300.0), t);
    return dvs.takeEvents();
  };
  const EventStream fine = run(1'000'000), coarse = run(100'000'000);
  ASSERT_GT(fine.size(), 1000u);
  ASSERT_EQ(fine.size(), coarse.size());
  for (size_t i = 0; i < fine.size(); ++i) {
    EXPECT_NEAR(static_cast<double>(fine[i].t_ns), static_cast<double>(coarse[i].t_ns), 2.0) << i;
    EXPECT_EQ(fine[i].x, coarse[i].x);
    EXPECT_EQ(fine[i].y, coarse[i].y);
    EXPECT_EQ(fine[i].label, coarse[i].label);
  }
}

TEST(Dvs, LeakEventsOfASettledPixelComeExactlyOneLeakPeriodApart) {
  // A static input at 1 kHz: after the first frames every block of pixels is settled and skipped until
  // its earliest leak crossing. With no mismatch, reset noise or refractory period, the leak moves the
  // reference by exactly one ON threshold per period, so a pixel woken late (its crossing already
  // past when it is next stepped) would show as one gap shorter or longer than the period.
  DvsOptions o = noiseless(80, 4);  // two whole 32-pixel blocks and a shorter one per row
  o.lowpass = true;
  o.leak_rate_hz = 5.0;
  o.leak_rate_sigma = 0.0;
  DvsEmulator dvs(o);
  for (std::int64_t t = 0; t <= 2 * kSecond; t += 1'000'000) dvs.addFrame(uniform(o, 300.0), t);
  std::vector<std::vector<std::int64_t>> times(80 * 4);
  for (const Event& e : dvs.takeEvents()) {
    EXPECT_EQ(e.label, EventLabel::kLeak);
    EXPECT_EQ(e.polarity, 1);
    times[static_cast<size_t>(e.y) * 80 + e.x].push_back(e.t_ns);
  }
  for (size_t i = 0; i < times.size(); ++i) {
    ASSERT_GE(times[i].size(), 9u) << i;  // 2 s at 5 Hz from a random phase: 9 or 10
    ASSERT_LE(times[i].size(), 10u) << i;
    EXPECT_GT(times[i][0], 0) << i;
    EXPECT_LE(times[i][0], 200'000'000) << i;
    // Within 50 ns: the leak's drift per ns is kept in single precision (a relative 6e-8, 12 ns of a
    // period); a late wake would be off by up to a frame, 1 ms.
    for (size_t k = 1; k < times[i].size(); ++k)
      EXPECT_NEAR(static_cast<double>(times[i][k] - times[i][k - 1]), 2e8, 50.0) << i << " " << k;
  }
}

TEST(Dvs, ResumingFromASavedStateGivesTheSameEvents) {
  DvsOptions o = noiseless(80, 10);  // two whole 32-pixel blocks and a shorter one per row
  o.lowpass = true;
  o.leak_rate_hz = 2.0;
  o.shot_noise_rate_hz = 1.0;
  o.refractory_s = 1e-3;
  o.reset_noise_sigma = 0.01;
  // Moving for 12 frames, then still: the state is saved while blocks of settled pixels are being
  // skipped until their leak events, which the resumed emulator must find again.
  auto frame = [&](int k) {
    std::vector<float> f = uniform(o, 1.0);
    for (size_t i = 0; i < f.size(); ++i)
      f[i] = static_cast<float>(100.0 * (1.5 + std::sin(0.3 * static_cast<double>(i) + 0.7 * std::min(k, 12))));
    return f;
  };
  constexpr int kFrames = 200, kSaved = 100;
  DvsEmulator whole(o), first(o), second(o);
  EventStream a, b;
  for (int k = 0; k < kFrames; ++k) {
    whole.addFrame(frame(k), k * 5'000'000);
    if (k < kSaved) first.addFrame(frame(k), k * 5'000'000);
  }
  a = whole.takeEvents();
  b = first.takeEvents();
  std::stringstream state;
  first.writeState(state);
  second.readState(state, "state");
  for (int k = kSaved; k < kFrames; ++k) second.addFrame(frame(k), k * 5'000'000);
  const EventStream rest = second.takeEvents();
  b.insert(b.end(), rest.begin(), rest.end());
  ASSERT_GT(a.size(), 100u);
  EXPECT_TRUE(a == b);
  std::stringstream junk("not a state");
  EXPECT_THROW(second.readState(junk, "junk"), InputError);
}

TEST(Dvs, StaticNoiselessSceneGivesNoEvents) {
  DvsOptions o = noiseless(40, 30);
  o.lowpass = true;
  o.refractory_s = 1e-3;
  o.threshold_sigma = 0.03;
  DvsEmulator dvs(o);
  std::vector<float> frame = uniform(o, 1.0);
  RandomSequence rng(5, RngStream::kTest);
  for (auto& v : frame) v = static_cast<float>(std::exp(rng.uniform(-3.0, 12.0)));  // 0.05 lux to 160 klx
  for (int f = 0; f < 20; ++f) dvs.addFrame(frame, f * 10'000'000);
  EXPECT_TRUE(dvs.takeEvents().empty());
}

TEST(Dvs, ThresholdMismatchHasTheConfiguredSpread) {
  DvsOptions o;
  o.threshold_sigma = 0.03;
  DvsEmulator dvs(o);
  double sum = 0, sum2 = 0;
  const int n = o.width * o.height;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) sum += dvs.thresholdOn(x, y), sum2 += dvs.thresholdOn(x, y) * dvs.thresholdOn(x, y);
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.2, 0.001);
  EXPECT_NEAR(sd / 0.03, 1.0, 0.05);
}

TEST(Dvs, DeterministicForASeedWhateverTheThreadCount) {
  auto run = [](int threads) {
    DvsOptions o;
    o.width = 64, o.height = 48;
    o.threads = threads;
    o.hot_pixel_fraction = 0.01;
    o.shot_noise_rate_hz = 5.0;
    o.jitter_s = 1e-5;
    DvsEmulator dvs(o);
    for (int f = 0; f < 30; ++f) {
      std::vector<float> frame(64 * 48);
      for (size_t i = 0; i < frame.size(); ++i)
        frame[i] = static_cast<float>(200.0 * (1.5 + std::sin(0.3 * f + 0.05 * static_cast<double>(i))));
      dvs.addFrame(frame, f * 2'000'000);
    }
    return dvs.takeEvents();
  };
  const EventStream one = run(1), two = run(2);
  ASSERT_GT(one.size(), 1000u);
  EXPECT_EQ(one, two);
  EXPECT_TRUE(std::is_sorted(one.begin(), one.end(), eventBefore));
}

TEST(Dvs, BadInputIsNamed) {
  DvsOptions o;
  o.threshold_on = -0.1;
  EXPECT_STREQ(leo::testing::optionErrorFrom([&] { DvsEmulator rejected(o); }).what(),
               "key 'threshold_on': expected a number > 0, got -0.1");
  DvsEmulator dvs(noiseless(2, 2));
  EXPECT_THROW(dvs.addFrame(std::vector<float>(3, 1.0f), 0), InputError);
  dvs.addFrame(std::vector<float>(4, 1.0f), 100);
  EXPECT_THROW(dvs.addFrame(std::vector<float>(4, 1.0f), 100), InputError);
}

}  // namespace
}  // namespace leo::eventcam
