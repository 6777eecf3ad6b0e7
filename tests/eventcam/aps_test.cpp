#include "leo/eventcam/aps.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <numeric>

#include "leo/core/error.h"
#include "leo/eventcam/io/aps_files.h"
#include "leo/core/time.h"
#include "temp_dir.h"
#include "option_error.h"

namespace leo::eventcam {
namespace {

// A small noiseless-FPN mono sensor, so each test controls the one effect it checks.
ApsOptions quietMono() {
  ApsOptions o;
  o.width = 64;
  o.height = 48;
  o.colour = false;
  o.prnu_sigma = 0.0;
  o.dsnu_e_per_s = 0.0;
  o.dark_current_e_per_s = 0.0;
  return o;
}

// The sensor-plane illuminance that collects `electrons` in one exposure.
double luxFor(double electrons, const ApsOptions& o) { return electrons / (photonsPerLuxSecond(o) * o.quantum_efficiency * o.exposure_s); }

TEST(Aps, UniformFieldJustBelowAndAboveFullWellSaturatesNoneOrAll) {
  const ApsOptions o = quietMono();
  const ApsSensor aps(o);
  const size_t n = static_cast<size_t>(o.width * o.height);
  // 3 % either side: twenty standard deviations of the shot noise and the read noise together.
  const ApsFrame below = aps.readOut(std::vector<float>(n, static_cast<float>(luxFor(0.97 * o.full_well_e, o))), 0, 0);
  const ApsFrame above = aps.readOut(std::vector<float>(n, static_cast<float>(luxFor(1.03 * o.full_well_e, o))), 0, 1);
  EXPECT_EQ(below.saturatedPercent(), 0.0);
  EXPECT_EQ(above.saturatedPercent(), 100.0);
  // A clipped well reads the same code everywhere but for read noise.
  const auto [lo, hi] = std::minmax_element(above.dn.begin(), above.dn.end());
  EXPECT_LE(*hi - *lo, 20);
}

TEST(Aps, ShotNoiseVarianceEqualsItsMean) {
  ApsOptions o = quietMono();
  o.width = 300;
  o.height = 300;
  o.read_noise_e = 0.0;
  o.conversion_gain_dn_per_e = 1.0;  // one DN per electron: the frame counts electrons
  o.black_level_dn = 0.0;
  o.full_well_e = 1000.0;
  const ApsSensor aps(o);
  const size_t n = static_cast<size_t>(o.width * o.height);
  for (double mean_e : {20.0, 400.0}) {  // both sides of the Poisson sampler's switch to its normal limit
    const ApsFrame f = aps.readOut(std::vector<float>(n, static_cast<float>(luxFor(mean_e, o))), 0, 7);
    double sum = 0, sq = 0;
    for (auto d : f.dn) sum += d;
    const double mean = sum / static_cast<double>(n);
    for (auto d : f.dn) sq += (d - mean) * (d - mean);
    const double var = sq / static_cast<double>(n - 1);
    EXPECT_NEAR(mean, mean_e, 0.01 * mean_e);
    // Rounding to whole DN adds 1/12 of a DN².
    EXPECT_NEAR(var - 1.0 / 12.0, mean_e, 0.05 * mean_e) << mean_e;
  }
}

TEST(Aps, ColourPixelSaturatesWhenAnyChannelClips) {
  ApsOptions o = quietMono();
  o.colour = true;
  const ApsSensor aps(o);
  const size_t n = static_cast<size_t>(o.width * o.height);
  std::vector<float> rgb(3 * n);
  const double blue_full = luxFor(o.full_well_e, o) / o.filter_b;
  for (size_t i = 0; i < n; ++i) {
    rgb[3 * i] = rgb[3 * i + 1] = static_cast<float>(0.01 * blue_full);
    rgb[3 * i + 2] = static_cast<float>(i < n / 4 ? 2.0 * blue_full : 0.5 * blue_full);  // blue clips in a quarter
  }
  const ApsFrame f = aps.readOut(rgb, 0, 0);
  EXPECT_EQ(f.channels, 3);
  EXPECT_NEAR(f.saturatedPercent(), 25.0, 1e-9);
  std::vector<std::uint8_t> roi(n, 0);
  for (size_t i = 0; i < n / 2; ++i) roi[i] = 1;
  EXPECT_NEAR(f.saturatedPercent(roi), 50.0, 1e-9);
  EXPECT_EQ(f.saturatedPercent(std::vector<std::uint8_t>(n, 0)), 0.0);
}

TEST(Aps, FixedPatternRepeatsAndTemporalNoiseDoesNot) {
  ApsOptions o = quietMono();
  o.prnu_sigma = 0.05;
  const ApsSensor a(o), b(o);
  const size_t n = static_cast<size_t>(o.width * o.height);
  const std::vector<float> field(n, static_cast<float>(luxFor(5000.0, o)));
  EXPECT_EQ(a.readOut(field, 0, 3).dn, b.readOut(field, 0, 3).dn);  // same seed, same frame: identical
  EXPECT_NE(a.readOut(field, 0, 3).dn, a.readOut(field, 0, 4).dn);  // next frame: new shot noise
}

TEST(Aps, ExposureIntegratesSubFramesExactlyForLinearRamps) {
  // Illuminance rising linearly 0 → 100 lx over 0..10 ms, sampled at uneven times; the mean over
  // [2, 6] ms is 40 lx exactly.
  ExposureIntegrator ex(2'000'000, 6'000'000, 2);
  for (std::int64_t t : {0, 1'500'000, 2'500'000, 3'000'000, 7'000'000}) {
    const float v = static_cast<float>(100.0 * static_cast<double>(t) / 10e6);
    ex.add({v, 5.0f}, t);
  }
  ASSERT_TRUE(ex.complete());
  const auto mean = ex.meanLux();
  EXPECT_NEAR(mean[0], 40.0, 1e-4);
  EXPECT_NEAR(mean[1], 5.0, 1e-6);
  ExposureIntegrator late(2'000'000, 6'000'000, 1);
  late.add({1.0f}, 3'000'000);
  late.add({1.0f}, 7'000'000);
  try {
    late.meanLux();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "exposure starting at 2000000 ns has no sub-frame at or before its start");
  }
}

TEST(Aps, OptionsCheckNamesTheBadValue) {
  ApsOptions o;
  o.exposure_s = 0.1;
  o.frame_rate_hz = 20.0;
  EXPECT_EQ(leo::testing::optionErrorFrom([&] { o.check(); }).field(), "exposure_s");
  o = ApsOptions{};
  o.fill_factor = 1.5;
  EXPECT_THROW(o.check(), OptionError);
}

TEST(ApsFiles, PngAndExrRoundTrip) {
  leo::testing::TempDir dir;
  ApsOptions o = quietMono();
  o.colour = true;
  const ApsSensor aps(o);
  const size_t n = static_cast<size_t>(o.width * o.height);
  std::vector<float> rgb(3 * n);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<float>(luxFor(30.0 * static_cast<double>(i % 1000), o));
  const ApsFrame f = aps.readOut(rgb, 0, 0);
  writeApsPng(dir.path() / "a.png", f, o.adc_bits);
  EXPECT_EQ(readApsPng(dir.path() / "a.png", o.adc_bits).dn, f.dn);
  writeApsExr(dir.path() / "a.exr", f);
  const ApsFrame back = readApsExr(dir.path() / "a.exr");
  EXPECT_EQ(back.dn, f.dn);
  EXPECT_EQ(back.saturated, f.saturated);
  const auto junk = dir.write("junk.png", "not a png");
  EXPECT_THROW(readApsPng(junk, 10), InputError);
}

}  // namespace
}  // namespace leo::eventcam

namespace leo::eventcam {
namespace {

// The recorders below see a brightness ramp, 10,000 electrons' worth of light per 30 ms, at the
// given sub-frame times; it returns the frames they read out.
std::vector<ApsFrame> recordRamp(ApsRecorder& rec, const ApsOptions& o, const std::vector<std::int64_t>& times_ns) {
  const size_t n = static_cast<size_t>(o.width * o.height);
  const double lux_per_s = luxFor(10000.0, o) / 0.03;
  std::vector<ApsFrame> frames;
  for (std::int64_t t : times_ns) {
    rec.addSubFrame(std::vector<float>(n, static_cast<float>(lux_per_s * static_cast<double>(t) * leo::kSecondsPerNs)), t);
    for (auto& f : rec.takeFrames()) frames.push_back(std::move(f));
  }
  return frames;
}

// Three 2 ms exposures from 5 ms, 10 ms apart, each reading the ramp as it is `into_exposure_s` after
// the exposure's start (its mean over the exposure is its value at the middle).
void expectRampReadouts(const std::vector<ApsFrame>& frames, const ApsOptions& o, double into_exposure_s) {
  ASSERT_EQ(frames.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(frames[k].t_start_ns, 5'000'000 + static_cast<std::int64_t>(k) * 10'000'000);
    EXPECT_EQ(frames[k].t_end_ns, frames[k].t_start_ns + 2'000'000);
    double mean = 0;
    for (auto d : frames[k].dn) mean += d;
    mean /= static_cast<double>(frames[k].dn.size());
    const double expected_e = 10000.0 * (static_cast<double>(frames[k].t_start_ns) * leo::kSecondsPerNs + into_exposure_s) / 0.03;
    EXPECT_NEAR(mean, o.black_level_dn + o.conversion_gain_dn_per_e * expected_e, 0.5) << k;
  }
}

// 100 frames/s of 2 ms exposures, the first at 5 ms.
ApsOptions rampOptions(int sub_frames_per_exposure) {
  ApsOptions o = quietMono();
  o.frame_rate_hz = 100.0;
  o.exposure_s = 2e-3;
  o.sub_frames_per_exposure = sub_frames_per_exposure;
  return o;
}

std::vector<std::int64_t> every4ms() {
  std::vector<std::int64_t> times;
  for (std::int64_t t = 0; t <= 32'000'000; t += 4'000'000) times.push_back(t);
  return times;
}

TEST(ApsRecorder, ReadsOutEachExposureOnceItsEndHasArrived) {
  const ApsOptions o = rampOptions(2);
  ApsRecorder rec(o, 5'000'000);
  const auto times = rec.subFrameTimes(0, 30'000'000);
  // Exposures at 5, 15, 25 ms, each sampled at start, middle and end.
  EXPECT_EQ(times, (std::vector<std::int64_t>{5'000'000, 6'000'000, 7'000'000, 15'000'000, 16'000'000, 17'000'000, 25'000'000, 26'000'000,
                                              27'000'000}));
  // The ramp sampled every 4 ms (not aligned with the exposures): each exposure reads the ramp's
  // mean over its own 2 ms.
  expectRampReadouts(recordRamp(rec, o, every4ms()), o, 1e-3);
}

TEST(ApsRecorder, HoldsTheExposuresStartWhenAskedForNoSubFrames) {
  ApsOptions o = rampOptions(0);
  ApsRecorder rec(o, 5'000'000);
  EXPECT_EQ(rec.subFrameTimes(0, 30'000'000), (std::vector<std::int64_t>{5'000'000, 15'000'000, 25'000'000}));
  EXPECT_EQ(rec.subFrameTimes(5'000'001, 25'000'000), (std::vector<std::int64_t>{15'000'000, 25'000'000}));
  // The ramp every 4 ms and at 15 ms: the first and last exposures are read from the two frames
  // around their starts (interpolated), the second from its own frame; each holds the ramp's value
  // at its start over its 2 ms.
  std::vector<std::int64_t> times = every4ms();
  times.insert(std::upper_bound(times.begin(), times.end(), 15'000'000), 15'000'000);
  expectRampReadouts(recordRamp(rec, o, times), o, 0.0);
  o.sub_frames_per_exposure = -1;
  try {
    o.check();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("0..1000 (0: the exposure's start, held)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace leo::eventcam
