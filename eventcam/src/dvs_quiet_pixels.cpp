#include "dvs_quiet_pixels.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "fast_math.h"

namespace leo::eventcam {
namespace {

// By value, not std::min/max's references: selects between addresses of locals keep GCC 12 from
// vectorising the loops.
template <typename T>
[[gnu::always_inline]] inline T lesser(T a, T b) { return a < b ? a : b; }
template <typename T>
[[gnu::always_inline]] inline T greater(T a, T b) { return a > b ? a : b; }

template <typename T>
[[gnu::always_inline]] inline T linLog(T e, T dark, T log_dark) {
  const T lg = fast_math::log(greater(e, dark));
  const T linear = log_dark + (e - dark) * (T(1) / dark);
  return e >= dark ? lg : linear;
}

// A pixel whose range of output comes within this of a threshold goes to the exact path: it covers
// the float rounding of the low-pass step and of the reference (1e-6 at a log of 10) several times.
constexpr float kThresholdMargin = 1e-5f;

// One pixel's interval. The photoreceptor: exact solution of τ y' = x - y for x linear over the
// interval, τ from the linear illuminance at its middle (exp of the mid log = √(E0 E1) on the log
// branch). The change detector: the reference at t0 is the stored one drifted by the leak since it
// was written. The low-pass output stays inside the hull of its start and the input, and within
// G · min(1, h / τ) of its start (|y'| = |x - y| / τ <= G / τ, G = |x0 - y0| + |x1 - x0|); if the range
// of y over the interval (with the interval's drift) keeps it inside both thresholds the pixel cannot
// fire. The reach bound keeps a dim, slow pixel under path-tracing noise on this path, the monotone
// case a pixel settling after a glint between its events. Returns whether the pixel was quiet (and
// then writes its new output).
template <bool kLowpass>
[[gnu::always_inline]] inline bool quietStep(float e0, float e1, float x0, float x1, float& y, double ref_at_t0, float on, float off,
                                             float drift, bool due, float h_s, float dark, float log_dark,
                                             float rate_per_lux, float min_rate, float max_rate) {
  const float y0 = y;
  float y1 = x1, reach = 1.0f;
  if constexpr (kLowpass) {
    const float e_linear = dark * (1.0f + 0.5f * (x0 + x1) - log_dark), e_log = std::sqrt(e0 * e1);
    const float e_mid = e1 < dark ? e_linear : e_log;
    const float rate = lesser(greater(rate_per_lux * e_mid, min_rate), max_rate);
    const float decay = fast_math::exp(greater(-h_s * rate, -80.0f));
    reach = lesser(1.0f, h_s * rate);
    const float slope_tau = (x1 - x0) / (h_s * rate);
    y1 = x1 - slope_tau + (y0 - x0 + slope_tau) * decay;
    // Within 1e-6 log units of its input the photoreceptor is at rest (as on the exact path).
    y1 = std::abs(y1 - x1) < 1e-6f ? x1 : y1;
  }
  // y' = (x - y) / τ is monotone in time for linear x, so when it has one sign at both ends y is
  // monotone and its range is exactly [y0, y1]; otherwise y turns once inside, within both bounds.
  const bool monotone = (x0 - y0) * (x1 - y1) >= 0.0f;
  const float travel = (std::abs(x0 - y0) + std::abs(x1 - x0)) * reach;
  const float lo = monotone ? lesser(y0, y1) : greater(lesser(lesser(x0, x1), y0), y0 - travel);
  const float hi = monotone ? greater(y0, y1) : lesser(greater(greater(x0, x1), y0), y0 + travel);
  const float ref0 = static_cast<float>(ref_at_t0);
  // Bitwise & keeps the test free of branches. Both ends on the same branch of the lin-log curve.
  const bool quiet = !due & (std::abs(x1 - x0) <= 0.25f) & ((e0 < dark) == (e1 < dark)) &
                     (hi - ref0 + drift < on - kThresholdMargin) & (lo - ref0 > kThresholdMargin - off);
  y = quiet ? y1 : y0;
  return quiet;
}

// Clones for the x86-64 v4 (AVX-512) and v3 (AVX2, FMA) levels, chosen at load time by CPU features;
// the default clone keeps the library runnable anywhere. Each machine always runs the same clone, so
// results stay deterministic there. `omp simd` (-fopenmp-simd: the pragma only, no OpenMP runtime)
// because GCC 12's cost model otherwise keeps the single-precision loops scalar.
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
int advance(const QuietFrame& f, const QuietRun& r, int n) {
  const float* __restrict lux = r.lux;
  const float* __restrict last_lux = r.last_lux;
  float* __restrict x0s = r.x0;
  float* __restrict x1s = r.x1;
  float* __restrict ys = r.y;
  const double* __restrict ref = r.ref;
  const double* __restrict ref_time_ns = r.ref_time_ns;
  const float* __restrict threshold_on = r.threshold_on;
  const float* __restrict threshold_off = r.threshold_off;
  const float* __restrict leak_per_ns = r.leak_per_ns;
  const double* __restrict due_ns = r.due_ns;
  const float dark = f.dark_lux, log_dark = f.log_dark, rate_per_lux = f.rate_per_lux, min_rate = f.min_rate, max_rate = f.max_rate;
  const double t0_ns = f.t0_ns, t1_ns = f.t1_ns;
  const float h_s = static_cast<float>((t1_ns - t0_ns) * 1e-9), span_ns = static_cast<float>(t1_ns - t0_ns);
  // Separate loops (through a short buffer) because GCC 12 vectorises each but not their fusion.
  constexpr int kChunk = 512;
  alignas(64) std::int32_t quiet[kChunk];
  int flagged = 0;
  for (int j0 = 0; j0 < n; j0 += kChunk) {
    const int m = lesser(kChunk, n - j0);
#pragma omp simd
    for (int j = j0; j < j0 + m; ++j) x0s[j] = linLog(last_lux[j], dark, log_dark), x1s[j] = linLog(lux[j], dark, log_dark);
    auto step = [&, j0](auto lowpass_on) {
      const float *__restrict e0s = last_lux + j0, *__restrict e1s = lux + j0, *__restrict xa = x0s + j0, *__restrict xb = x1s + j0;
      const float *__restrict on = threshold_on + j0, *__restrict off = threshold_off + j0, *__restrict leak = leak_per_ns + j0;
      const double *__restrict refs = ref + j0, *__restrict ref_ts = ref_time_ns + j0, *__restrict due = due_ns + j0;
      float* __restrict y = ys + j0;
#pragma omp simd
      for (int k = 0; k < m; ++k) {
        const double ref_at_t0 = refs[k] - static_cast<double>(leak[k]) * (t0_ns - ref_ts[k]);
        quiet[k] = quietStep<decltype(lowpass_on)::value>(e0s[k], e1s[k], xa[k], xb[k], y[k], ref_at_t0, on[k], off[k], leak[k] * span_ns,
                                                          due[k] <= t1_ns, h_s, dark, log_dark, rate_per_lux, min_rate, max_rate);
      }
    };
    if (f.lowpass)
      step(std::true_type{});
    else
      step(std::false_type{});
    // Branch-free compaction: about one pixel in twenty is flagged, at random.
    for (int k = 0; k < m; ++k) r.flagged[flagged] = j0 + k, flagged += 1 - quiet[k];
  }
  return flagged;
}

}  // namespace

int advanceQuietPixels(const QuietFrame& frame, const QuietRun& run, int n) { return advance(frame, run, n); }

float photoreceptorLogFloat(float e, float dark, float log_dark) { return linLog(e, dark, log_dark); }

double photoreceptorLogFast(double e, double dark, double log_dark) { return linLog(e, dark, log_dark); }

}  // namespace leo::eventcam
