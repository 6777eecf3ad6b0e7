// The DVS emulator's internal kernels against their definitions: the vectorisable exp/log against
// libm, the first-order crossing solver against the closed-form crossings of an exponential, and
// the quiet-pixel fast path against the exact path it stands in for.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dvs_quiet_pixels.h"
#include "fast_math.h"
#include "first_order_crossings.h"
#include "leo/core/rng.h"
#include "leo/eventcam/dvs.h"
#include "leo/core/time.h"

namespace leo::eventcam {
namespace {

// One frame of one pixel through the exact solver as the emulator runs it: pieces of at most a
// quarter log unit, each with τ from its middle illuminance on the lin-log curve. on_event(t_s,
// polarity) returns the reference's jump.
template <typename OnEvent>
void exactFrame(const DvsOptions& o, double t0_ns, double frame_s, double x0, double x1, double theta, double refractory_s,
                DetectorState& st, OnEvent&& on_event) {
  const double log_dark = std::log(o.darkIlluminanceLux());
  const int pieces = static_cast<int>(std::max(1.0, std::ceil(std::abs(x1 - x0) / 0.25)));
  for (int k = 0; k < pieces; ++k) {
    FirstOrderInterval in;
    in.start_ns = t0_ns + frame_s * leo::kNsPerSecond * k / pieces;
    in.duration_s = frame_s / pieces;
    in.x_start = x0 + (x1 - x0) * k / pieces, in.x_end = x0 + (x1 - x0) * (k + 1) / pieces;
    const double x_mid = (in.x_start + in.x_end) / 2;
    const double e_mid = x_mid >= log_dark ? std::exp(x_mid) : o.darkIlluminanceLux() * (1.0 + x_mid - log_dark);
    in.tau_s = 1.0 / (2.0 * M_PI * lowpassCutoffHz(e_mid, o));
    advanceFirstOrder(in, theta, theta, refractory_s, st,
                      [&](double u, int polarity) { return on_event(in.start_ns * leo::kSecondsPerNs + u, polarity); });
  }
}

double ulps(double got, double want) { return std::abs(got - want) / (std::nextafter(std::abs(want), INFINITY) - std::abs(want)); }

TEST(FastMath, DoubleLogIsWithinTwoUlpOfLibm) {
  RandomSequence rng(3, RngStream::kTest);
  double worst_log = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double y = std::exp(rng.uniform(-700.0, 700.0));
    if (std::abs(y - 1.0) > 1e-3) worst_log = std::max(worst_log, ulps(fast_math::log(y), std::log(y)));
  }
  EXPECT_LE(worst_log, 2.0);
  // Near 1, log's relative error stays small too (the atanh series has no cancellation).
  for (const double y : {1.0 + 1e-7, 1.0 - 1e-7, 0.7071067811865476, 1.4142135623730951})
    EXPECT_NEAR(fast_math::log(y), std::log(y), 4e-16 * std::max(1.0, std::abs(std::log(y)))) << y;
  EXPECT_EQ(fast_math::log(1.0), 0.0);
}

double ulpsOfFloat(float got, double want) {
  const float w = static_cast<float>(want);
  return std::abs(static_cast<double>(got) - want) / static_cast<double>(std::nextafter(std::abs(w), INFINITY) - std::abs(w));
}

TEST(FastMath, SinglePrecisionExpAndLogAreWithinTwoUlpOfTheirCorrectlyRoundedValues) {
  RandomSequence rng(4, RngStream::kTest);
  double worst_exp = 0.0, worst_log = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const auto x = static_cast<float>(rng.uniform(-87.0, 88.0));
    worst_exp = std::max(worst_exp, ulpsOfFloat(fast_math::exp(x), std::exp(static_cast<double>(x))));
    const auto y = static_cast<float>(std::exp(rng.uniform(-87.0, 88.0)));
    if (std::abs(y - 1.0f) > 1e-3f) worst_log = std::max(worst_log, ulpsOfFloat(fast_math::log(y), std::log(static_cast<double>(y))));
  }
  EXPECT_LE(worst_exp, 2.0);
  EXPECT_LE(worst_log, 2.0);
  for (const float y : {1.0f + 1e-6f, 1.0f - 1e-6f, 0.70710678f, 1.41421356f})
    EXPECT_NEAR(fast_math::log(y), std::log(static_cast<double>(y)), 3e-7 * std::max(1.0, std::abs(std::log(static_cast<double>(y))))) << y;
  EXPECT_EQ(fast_math::log(1.0f), 0.0f);
  EXPECT_EQ(fast_math::exp(0.0f), 1.0f);
}

TEST(FirstOrderCrossings, ExponentialDecayCrossesEveryOffThresholdAtItsClosedFormTime) {
  // A photoreceptor at y0 whose input drops to x at u = 0 relaxes as y = x + (y0 - x) e^(-u/τ); with
  // no refractory period and no leak the n-th OFF event is where y has fallen by n θ.
  const double x = 3.0, y0 = 8.5, tau = 0.026, theta = 0.2;
  FirstOrderInterval in;
  in.duration_s = 0.2;
  in.x_start = in.x_end = x;
  in.tau_s = tau;
  DetectorState st{y0, y0, false, 0};
  std::vector<double> times;
  advanceFirstOrder(in, theta, theta, 0.0, st, [&](double u, int polarity) {
    EXPECT_EQ(polarity, -1);
    times.push_back(u);
    return -theta;
  });
  const int expected = static_cast<int>(std::floor((y0 - x) * (1.0 - std::exp(-0.2 / tau)) / theta));
  ASSERT_EQ(static_cast<int>(times.size()), expected);
  for (size_t n = 0; n < times.size(); ++n)
    EXPECT_NEAR(times[n], -tau * std::log(1.0 - (static_cast<double>(n) + 1.0) * theta / (y0 - x)), 1e-12) << n;
  EXPECT_NEAR(st.y, x + (y0 - x) * std::exp(-0.2 / tau), 1e-12);
}

TEST(FirstOrderCrossings, SplittingTheIntervalDoesNotMoveAnyCrossing) {
  // A ramp with a turning point inside (y starts above a rising input, falls, then follows it), with
  // leak and a refractory period: one interval or 7 pieces must give the same events.
  const double tau = 0.01, theta = 0.15, refractory = 2e-3, drift = 0.4;
  auto run = [&](int pieces) {
    DetectorState st{2.0, 1.9, false, 0};
    std::vector<std::pair<double, int>> events;
    for (int k = 0; k < pieces; ++k) {
      FirstOrderInterval in;
      in.start_ns = leo::kNsPerSecond * 0.1 * k / pieces;
      in.duration_s = 0.1 / pieces;
      in.x_start = 1.0 + 12.0 * 0.1 * k / pieces;
      in.x_end = 1.0 + 12.0 * 0.1 * (k + 1) / pieces;
      in.tau_s = tau;
      in.drift_per_s = drift;
      advanceFirstOrder(in, theta, theta, refractory, st, [&](double u, int polarity) {
        events.push_back({in.start_ns * leo::kSecondsPerNs + u, polarity});
        return polarity > 0 ? theta : -theta;
      });
    }
    return events;
  };
  const auto one = run(1), seven = run(7);
  ASSERT_GT(one.size(), 5u);
  ASSERT_EQ(one.size(), seven.size());
  bool saw_off = false, saw_on = false;
  for (size_t n = 0; n < one.size(); ++n) {
    EXPECT_NEAR(one[n].first, seven[n].first, 2e-9) << n;  // ready times are whole nanoseconds
    EXPECT_EQ(one[n].second, seven[n].second) << n;
    saw_off |= one[n].second<0, saw_on |= one[n].second> 0;
    if (n > 0) {
      EXPECT_GE(one[n].first - one[n - 1].first, refractory - 1e-9) << n;
    }
  }
  EXPECT_TRUE(saw_off && saw_on);
}

TEST(DvsFastPath, QuietPixelsMatchTheExactPathTheyStandIn) {
  // The same noisy, mostly sub-threshold sequence through the emulator (fast path for quiet
  // pixels, in single precision) and through the exact solver run pixel by pixel in double: the same
  // photoreceptor outputs, to float rounding.
  DvsOptions o;
  o.width = 80, o.height = 8;  // two whole 32-pixel blocks and a shorter one per row
  o.shot_noise_rate_hz = 0.0, o.leak_rate_hz = 0.0, o.threshold_sigma = 0.0, o.refractory_s = 0.0;
  o.threshold_on = o.threshold_off = 50.0;  // nothing fires: every step is a quiet one
  DvsEmulator dvs(o);
  RandomSequence rng(5, RngStream::kTest);
  const size_t width = 80, n = width * 8;
  std::vector<float> frame(n);
  std::vector<double> y(n), x(n);
  const double log_dark = std::log(o.darkIlluminanceLux());
  for (int f = 0; f < 60; ++f) {
    // Each run of 32 pixels changes in one frame of twenty and repeats its values in between but for
    // one pixel now and then, so that the bright runs settle and take the fast path's shortcuts for
    // static, resting blocks and for blocks with a lone changing pixel. The first two rows mix in
    // dark pixels, which never settle.
    for (size_t i = 0; i < n; ++i) {
      const auto run = static_cast<int>((i / width) * 3 + i % width / 32), offset = static_cast<int>(i % width % 32);
      if (f == 0 || (f + run) % 20 == 0 || (f % 10 == 5 && offset == f % 32))
        frame[i] = static_cast<float>((i < 2 * width && i % 3 == 0 ? 0.02 : 5.0 + 3000.0 * static_cast<double>(i) / n) *
                                      std::exp(0.05 * rng.normal()));
    }
    const std::int64_t t_ns = 1'000'000LL * f;
    dvs.addFrame(frame, t_ns);
    for (size_t i = 0; i < n; ++i) {
      const double x1 = photoreceptorLogFloat(frame[i], static_cast<float>(o.darkIlluminanceLux()), static_cast<float>(log_dark));
      if (f > 0) {
        DetectorState st{y[i], y[i], false, 0};
        exactFrame(o, 0.0, 1e-3, x[i], x1, 50.0, 0.0, st, [](double, int) { return 0.0; });
        y[i] = static_cast<float>(std::abs(st.y - x1) < 1e-6 ? x1 : st.y);  // the emulator keeps y in float
      } else {
        y[i] = x1;
      }
      x[i] = x1;
    }
  }
  for (size_t i = 0; i < n; ++i)
    EXPECT_NEAR(dvs.filteredLog(static_cast<int>(i % width), static_cast<int>(i / width)), y[i], 2e-6 * std::max(1.0, std::abs(y[i]))) << i;
  EXPECT_TRUE(dvs.takeEvents().empty());
}

TEST(DvsFastPath, FiringPixelsGiveTheExactSolversEvents) {
  // Jumps of 0.45 log units fire a pixel once or twice, its photoreceptor lags behind, and its
  // refractory period ends one frame later, in an interval the fast path takes (re-memorising the
  // reference there). The emulator against the exact solver run pixel by pixel in double, keeping y
  // in float as the emulator does: the same events, at the same times.
  DvsOptions o;
  o.width = 80, o.height = 4;  // two whole 32-pixel blocks and a shorter one per row
  o.shot_noise_rate_hz = 0.0, o.leak_rate_hz = 0.0, o.threshold_sigma = 0.0;
  const double theta = 0.2, refractory_s = 0.5e-3;
  o.threshold_on = o.threshold_off = theta;
  o.refractory_s = refractory_s;
  DvsEmulator dvs(o);
  const size_t width = 80, n = width * 4;
  const double log_dark = std::log(o.darkIlluminanceLux());
  struct Reference {
    DetectorState st;
    double x = 0.0;
    std::vector<std::pair<double, int>> events;
  };
  std::vector<Reference> reference(n);
  std::vector<std::vector<std::pair<double, int>>> emulated(n);
  std::vector<float> frame(n);
  std::vector<int> level(n, 0);
  for (int f = 0; f < 40; ++f) {
    for (size_t i = 0; i < n; ++i) {
      if (f > 0 && (f + static_cast<int>(i % 7)) % 6 == 0) level[i] += (f / 6 + static_cast<int>(i)) % 2 == 0 ? 1 : -1;
      frame[i] = static_cast<float>((300.0 + 40.0 * static_cast<double>(i % width)) * std::exp(0.45 * level[i]));
    }
    const std::int64_t t0_ns = 1'000'000LL * (f - 1), t1_ns = 1'000'000LL * f;
    dvs.addFrame(frame, t1_ns);
    for (const Event& e : dvs.takeEvents())
      emulated[static_cast<size_t>(e.y) * width + e.x].push_back({static_cast<double>(e.t_ns) * leo::kSecondsPerNs, e.polarity});
    for (size_t i = 0; i < n; ++i) {
      Reference& r = reference[i];
      const double x1 = photoreceptorLogFloat(frame[i], static_cast<float>(o.darkIlluminanceLux()), static_cast<float>(log_dark));
      if (f == 0) {
        r.st = {x1, x1, false, 0};
      } else {
        exactFrame(o, static_cast<double>(t0_ns), 1e-3, r.x, x1, theta, refractory_s, r.st, [&](double t_s, int polarity) {
          r.events.push_back({t_s, polarity});
          return polarity * theta;
        });
        if (!r.st.reset_pending && std::abs(r.st.y - x1) < 1e-6) r.st.y = x1;
        r.st.y = static_cast<float>(r.st.y);
      }
      r.x = x1;
    }
  }
  size_t total = 0;
  for (size_t i = 0; i < n; ++i) {
    ASSERT_EQ(emulated[i].size(), reference[i].events.size()) << "pixel " << i;
    for (size_t k = 0; k < emulated[i].size(); ++k) {
      EXPECT_EQ(emulated[i][k].second, reference[i].events[k].second) << i << " " << k;
      EXPECT_NEAR(emulated[i][k].first, reference[i].events[k].first, 1e-6) << i << " " << k;
    }
    total += emulated[i].size();
  }
  EXPECT_GT(total, 5 * n);  // every pixel fired repeatedly
}

}  // namespace
}  // namespace leo::eventcam
