#include "dvs_quiet_pixels.h"

#include <algorithm>
#include <cmath>

#include "fast_math.h"

namespace leo::eventcam {
namespace {

[[gnu::always_inline]] inline double linLog(double e, double dark, double log_dark) {
  const double lg = fast_math::log(std::max(e, dark));
  const double linear = log_dark + (e - dark) * (1.0 / dark);
  return e >= dark ? lg : linear;
}

// The photoreceptor: exact solution of τ y' = x - y for x linear over the interval, τ from the linear
// illuminance at its middle (exp of the mid log = √(E0 E1) on the log branch). Writes the candidate
// outputs to y_new, and to reach the fraction min(1, h / τ) of the largest gap between input and
// output by which the output can move in the interval; the change detector decides what is kept.
[[gnu::always_inline]] inline void lowpassStep(const QuietFrame& f, const float* __restrict lux, const float* __restrict last_lux,
                                               const double* __restrict x0s, const double* __restrict ys,
                                               const double* __restrict x1s, double* __restrict y_new,
                                               double* __restrict reach, int m) {
  const double h_s = (f.t1_ns - f.t0_ns) * 1e-9, dark = f.dark_lux, log_dark = f.log_dark;
  const double rate_per_lux = f.rate_per_lux, min_rate = f.min_rate, max_rate = f.max_rate;
  for (int k = 0; k < m; ++k) {
    const double e0 = last_lux[k], e1 = lux[k];
    const double x0 = x0s[k], x1 = x1s[k];
    const double e_linear = dark * (1.0 + 0.5 * (x0 + x1) - log_dark), e_log = std::sqrt(e0 * e1);
    const double e_mid = e1 < dark ? e_linear : e_log;
    const double rate = std::min(std::max(rate_per_lux * e_mid, min_rate), max_rate);
    const double decay = fast_math::exp(std::max(-h_s * rate, -700.0));
    reach[k] = std::min(1.0, h_s * rate);
    const double slope_tau = (x1 - x0) / (h_s * rate);
    const double y1 = x1 - slope_tau + (ys[k] - x0 + slope_tau) * decay;
    // Within 1e-6 log units of its input the photoreceptor is at rest (as on the exact path).
    y_new[k] = std::abs(y1 - x1) < 1e-6 ? x1 : y1;
  }
}

// The change detector. The reference at t0 is the stored one drifted by the leak since it was written.
// The low-pass output stays inside the hull of its start and the input, and within G · reach of its
// start (|y'| = |x - y| / τ <= G / τ, G = |x0 - y0| + |x1 - x0|); if the range of y over the interval
// (with the interval's drift) keeps it inside both thresholds the pixel cannot fire. The reach bound
// keeps a dim, slow pixel under path-tracing noise on this path, the monotone case a pixel settling
// after a glint between its events. Quiet pixels take their new state; the others are flagged and
// left untouched.
[[gnu::always_inline]] inline std::int64_t changeDetector(const QuietFrame& f, const float* __restrict lux, const float* __restrict last_lux,
                                                  const double* __restrict x0s, double* __restrict ys, const double* __restrict x1s,
                                                  const double* __restrict y_new, const double* __restrict reach,
                                                  const double* __restrict ref,
                                                  const double* __restrict ref_time_ns, const float* __restrict threshold_on,
                                                  const float* __restrict threshold_off, const float* __restrict leak_per_ns,
                                                  const double* __restrict due_ns, std::int64_t* __restrict needs_exact, int m) {
  std::int64_t flagged = 0;
  const double t0_ns = f.t0_ns, t1_ns = f.t1_ns, span_ns = t1_ns - t0_ns, dark = f.dark_lux;
  for (int k = 0; k < m; ++k) {
    const double e0 = last_lux[k], e1 = lux[k];
    const double x0 = x0s[k], x1 = x1s[k], y0 = ys[k];
    const double leak = leak_per_ns[k], on = threshold_on[k], off = threshold_off[k];
    const double ref0 = ref[k] - leak * (t0_ns - ref_time_ns[k]);
    const double drift = leak * span_ns;
    // y' = (x - y) / τ is monotone in time for linear x, so when it has one sign at both ends y is
    // monotone and its range is exactly [y0, y1] (1e-6 covers the snap to rest); otherwise y turns
    // once inside, within both bounds above.
    const double y1 = y_new[k];
    const bool monotone = (x0 - y0) * (x1 - y1) >= 0.0;
    const double travel = (std::abs(x0 - y0) + std::abs(x1 - x0)) * reach[k];
    const double lo = monotone ? std::min(y0, y1) - 1e-6 : std::max(std::min(std::min(x0, x1), y0), y0 - travel);
    const double hi = monotone ? std::max(y0, y1) + 1e-6 : std::min(std::max(std::max(x0, x1), y0), y0 + travel);
    // Bitwise & keeps the test free of branches. Both ends on the same branch of the lin-log curve.
    const bool quiet = (due_ns[k] > t1_ns) & (std::abs(x1 - x0) <= 0.25) & ((e0 < dark) == (e1 < dark)) &
                       (hi - ref0 + drift < on) & (lo - ref0 > -off);
    ys[k] = quiet ? y_new[k] : y0;
    needs_exact[k] = quiet ? 0 : 1;
    flagged += quiet ? 0 : 1;
  }
  return flagged;
}

// Clones for the x86-64 v4 (AVX-512) and v3 (AVX2, FMA) levels, chosen at load time by CPU features; the default clone keeps the library
// runnable anywhere. Each machine always runs the same clone, so results stay deterministic there.
// The loops are separate (through a short buffer) because GCC 12 vectorises each but not their fusion.
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
int advance(const QuietFrame& f, const QuietRun& r, int n) {
  {
    const float* __restrict lux = r.lux;
    const float* __restrict last_lux = r.last_lux;
    double* __restrict x0 = r.x0;
    double* __restrict x1 = r.x1;
    for (int j = 0; j < n; ++j) x0[j] = linLog(last_lux[j], f.dark_lux, f.log_dark), x1[j] = linLog(lux[j], f.dark_lux, f.log_dark);
  }
  std::int64_t flagged = 0;
  constexpr int kChunk = 512;
  alignas(64) double y_new[kChunk];
  alignas(64) double reach[kChunk];
  for (int j0 = 0; j0 < n; j0 += kChunk) {
    const int m = std::min(kChunk, n - j0);
    if (f.lowpass)
      lowpassStep(f, r.lux + j0, r.last_lux + j0, r.x0 + j0, r.y + j0, r.x1 + j0, y_new, reach, m);
    else
      std::copy(r.x1 + j0, r.x1 + j0 + m, y_new), std::fill(reach, reach + m, 1.0);
    flagged += changeDetector(f, r.lux + j0, r.last_lux + j0, r.x0 + j0, r.y + j0, r.x1 + j0, y_new, reach, r.ref + j0, r.ref_time_ns + j0,
                   r.threshold_on + j0, r.threshold_off + j0, r.leak_per_ns + j0, r.due_ns + j0, r.needs_exact + j0, m);
  }
  return static_cast<int>(flagged);
}

}  // namespace

int advanceQuietPixels(const QuietFrame& frame, const QuietRun& run, int n) { return advance(frame, run, n); }

double photoreceptorLogFast(double e, double dark, double log_dark) { return linLog(e, dark, log_dark); }

}  // namespace leo::eventcam
