#include "dvs_quiet_pixels.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fast_math.h"
#include "leo/core/time.h"

namespace leo::eventcam {
namespace {

// By value, not std::min/max's references: selects between addresses of locals keep GCC 12 from
// vectorising the loops.
template <typename T>
[[gnu::always_inline]] inline T lesser(T a, T b) {
  return a < b ? a : b;
}
template <typename T>
[[gnu::always_inline]] inline T greater(T a, T b) {
  return a > b ? a : b;
}

template <typename T>
[[gnu::always_inline]] inline T linLog(T e, T dark, T log_dark) {
  const T lg = fast_math::log(greater(e, dark));
  const T linear = log_dark + (e - dark) * (T(1) / dark);
  return e >= dark ? lg : linear;
}

// A pixel whose range of output comes within this of a threshold goes to the exact path: it covers
// the float rounding of the low-pass step and of the reference (1e-6 at a log of 10) several times.
constexpr float kThresholdMargin = 1e-5f;

// What every pixel of the frame shares.
struct FrameConstants {
  double t0_ns, t1_ns;
  float h_s, span_ns, dark, log_dark, rate_per_lux, min_rate, max_rate;
};

// One pixel's interval. The photoreceptor: exact solution of τ y' = x - y for x linear over the
// interval, τ from the linear illuminance at its middle (exp of the mid log = √(E0 E1) on the log
// branch). The change detector: the reference at t0 is the stored one drifted by the leak since it
// was written. The low-pass output stays inside the hull of its start and the input, and within
// G · min(1, h / τ) of its start (|y'| = |x - y| / τ <= G / τ, G = |x0 - y0| + |x1 - x0|); if the range
// of y over the interval (with the interval's drift) keeps it inside both thresholds the pixel cannot
// fire. The reach bound keeps a dim, slow pixel under path-tracing noise on this path, the monotone
// case a pixel settling after a glint between its events. A pixel refractory for the whole interval
// cannot fire at all; one that becomes ready inside it (kResets) re-memorises its reference there,
// y(t_ready), and is quiet if y's range stays inside the thresholds around that. Returns whether the
// pixel was quiet, and then writes its new state.
// The reference at t0: the stored one drifted by the leak since it was written.
[[gnu::always_inline]] inline float referenceAtStart(const FrameConstants& c, double ref, double ref_time_ns, float leak_per_ns) {
  return static_cast<float>(ref - static_cast<double>(leak_per_ns) * (c.t0_ns - ref_time_ns));
}

// Whether an output ranging over [lo, hi], against the reference ref0 drifting towards ON over the
// interval, stays inside both thresholds by the margin. Bitwise & keeps the test free of branches.
[[gnu::always_inline]] inline bool insideThresholds(const FrameConstants& c, float lo, float hi, float ref0, float on, float off,
                                                    float leak_per_ns) {
  const float drift = leak_per_ns * c.span_ns;
  return (hi - ref0 + drift < on - kThresholdMargin) & (lo - ref0 > kThresholdMargin - off);
}

template <bool kLowpass, bool kResets>
[[gnu::always_inline]] inline bool quietStep(const FrameConstants& c, float e0, float e1, float x0, float x1, float& y, double& ref,
                                             double& ref_time_ns, double& ready_ns, float on, float off, float leak_per_ns,
                                             bool exact_only) {
  const float y0 = y;
  float y1 = x1, reach = 1.0f, rate = 0.0f, slope_tau = 0.0f;
  if constexpr (kLowpass) {
    const float e_linear = c.dark * (1.0f + 0.5f * (x0 + x1) - c.log_dark), e_log = std::sqrt(e0 * e1);
    const float e_mid = e1 < c.dark ? e_linear : e_log;
    rate = lesser(greater(c.rate_per_lux * e_mid, c.min_rate), c.max_rate);
    const float a = c.h_s * rate;  // the interval in time constants
    const float decay = fast_math::exp(greater(-a, -80.0f));
    reach = lesser(1.0f, a);
    slope_tau = (x1 - x0) / a;
    // y1 = x1 - slope_tau + (y0 - x0 + slope_tau) decay, written as y0 + g (x0 - y0) + (x1 - x0) k with
    // g = 1 - e^-a and k = 1 - g / a: the first form cancels two terms of size slope_tau, so that in
    // single precision an interval of a few ns (a ~ 1e-7, decay == 1.0f) passed a step straight to the
    // output and one of a ~ 1e-3 missed its time constant by several per cent. Below a = 0.1 both from
    // their series (error < a^5 / 120).
    const bool short_interval = a < 0.1f;
    const float g = short_interval ? a * (1.0f - a * (0.5f - a * (1.0f / 6.0f - a * (1.0f / 24.0f)))) : 1.0f - decay;
    const float k = short_interval ? a * (0.5f - a * (1.0f / 6.0f - a * (1.0f / 24.0f - a * (1.0f / 120.0f)))) : 1.0f - g / a;
    y1 = y0 + g * (x0 - y0) + (x1 - x0) * k;
  }
  const bool refractory_throughout = kResets && ready_ns > c.t1_ns;
  const bool resets = kResets & (ready_ns > c.t0_ns) & (ready_ns <= c.t1_ns);
  // Within 1e-6 log units of its input the photoreceptor is at rest (as on the exact path, which
  // leaves a refractory pixel be).
  if constexpr (kLowpass) y1 = (std::abs(y1 - x1) < 1e-6f) & !refractory_throughout ? x1 : y1;
  // y' = (x - y) / τ is monotone in time for linear x, so when it has one sign at both ends y is
  // monotone and its range is exactly [y0, y1]; otherwise y turns once inside, within both bounds.
  const bool monotone = (x0 - y0) * (x1 - y1) >= 0.0f;
  const float travel = (std::abs(x0 - y0) + std::abs(x1 - x0)) * reach;
  const float lo = monotone ? lesser(y0, y1) : greater(lesser(lesser(x0, x1), y0), y0 - travel);
  const float hi = monotone ? greater(y0, y1) : lesser(greater(greater(x0, x1), y0), y0 + travel);
  float ref0 = referenceAtStart(c, ref, ref_time_ns, leak_per_ns);
  float y_ready = 0.0f;
  if constexpr (kResets) {
    // Clamped so that a lane without a reset computes with finite numbers too.
    const float u_s = lesser(greater(static_cast<float>((ready_ns - c.t0_ns) * kSecondsPerNs), 0.0f), c.h_s);
    y_ready = x0 + (x1 - x0) * (u_s / c.h_s);
    if constexpr (kLowpass) y_ready += (y0 - x0 + slope_tau) * fast_math::exp(greater(-u_s * rate, -80.0f)) - slope_tau;
    ref0 = resets ? y_ready : ref0;
  }
  // Both ends on the same branch of the lin-log curve.
  const bool inside = insideThresholds(c, lo, hi, ref0, on, off, leak_per_ns);
  const bool quiet = !exact_only & (std::abs(x1 - x0) <= 0.25f) & ((e0 < c.dark) == (e1 < c.dark)) & (refractory_throughout | inside);
  y = quiet ? y1 : y0;
  if constexpr (kResets) {
    const bool write = quiet & resets;
    ref = write ? static_cast<double>(y_ready) : ref;
    ref_time_ns = write ? ready_ns : ref_time_ns;
    ready_ns = write ? kNoReset : ready_ns;
  }
  return quiet;
}

// The quiet test of a pixel at rest on a static input (y = x0 = x1), with no reset pending: its
// output stays put and only the leak moves the change detector.
[[gnu::always_inline]] inline bool restingQuiet(const FrameConstants& c, float y, double ref, double ref_time_ns, float on, float off,
                                                float leak_per_ns, bool exact_only) {
  return (!exact_only) & insideThresholds(c, y, y, referenceAtStart(c, ref, ref_time_ns, leak_per_ns), on, off, leak_per_ns);
}

struct Kernel {
  const QuietRun& r;
  FrameConstants c;

  // Pixel i of the run through the whole step from illuminance e0 and input log x0 to x1, which the
  // block passes because it writes them (members, not lambdas: a lambda would be compiled for the
  // default target only, outside the clones).
  // kAnyExact: the block has a pixel that always takes the exact path, so each pixel's schedule says
  // whether it is one; without, the 8-byte schedule is not read at all (the kernel is bound by the
  // bytes it streams, some 60 a pixel).
  template <bool kLowpass, bool kResets, bool kAnyExact>
  [[gnu::always_inline]] inline std::int32_t pixelStep(int i, float e0, float x0, float x1) const {
    return quietStep<kLowpass, kResets>(c, e0, r.lux[i], x0, x1, r.y[i], r.ref[i], r.ref_time_ns[i], r.ready_ns[i], r.threshold_on[i],
                                        r.threshold_off[i], r.leak_per_ns[i], kAnyExact && r.due_ns[i] == kAlwaysExact);
  }

  // Every pixel of the block through the whole step.
  template <bool kLowpass, bool kResets, bool kAnyExact>
  [[gnu::always_inline]] inline void fullStep(int j0, int m, const float* __restrict e0, const float* __restrict x0, float* __restrict x1,
                                              std::int32_t* __restrict quiet) const {
    const float* __restrict e1 = r.lux + j0;
#pragma omp simd
    for (int k = 0; k < m; ++k) x1[k] = linLog(e1[k], c.dark, c.log_dark);
    // Each pixel's step is one long chain of dependent operations (square root, exp, division, the
    // range tests); two pixels half a block apart in each iteration let the core overlap two chains,
    // about 5 % faster on the bench's frames at one thread than one (four, over 64-pixel blocks, was
    // slower).
    if (m == kBlock) {
      constexpr int kHalf = kBlock / 2;
#pragma omp simd
      for (int k = 0; k < kHalf; ++k) {
        quiet[k] = pixelStep<kLowpass, kResets, kAnyExact>(j0 + k, e0[k], x0[k], x1[k]);
        quiet[k + kHalf] = pixelStep<kLowpass, kResets, kAnyExact>(j0 + k + kHalf, e0[k + kHalf], x0[k + kHalf], x1[k + kHalf]);
      }
    } else {
#pragma omp simd
      for (int k = 0; k < m; ++k) quiet[k] = pixelStep<kLowpass, kResets, kAnyExact>(j0 + k, e0[k], x0[k], x1[k]);
    }
  }

  // The settled bound of a pixel at rest at t1 (output on its input y, no reset pending): the leak only
  // raises d = y - ref, so it stays clear of the OFF threshold from here on if it is now, and of the ON
  // one until the drift has used up the gap. In double precision and with the margin, so that the
  // exact path, deciding in double, could not fire it before then.
  [[gnu::always_inline]] inline double settledUntil(float y, double ref, double ref_time_ns, float on, float off, float leak_per_ns) const {
    const double d = static_cast<double>(y) - (ref - static_cast<double>(leak_per_ns) * (c.t1_ns - ref_time_ns));
    const double gap_on = static_cast<double>(on) - static_cast<double>(kThresholdMargin) - d;
    const bool inside = (gap_on > 0.0) & (d > static_cast<double>(kThresholdMargin) - static_cast<double>(off));
    return inside ? c.t1_ns + gap_on / static_cast<double>(leak_per_ns) : kNotSettled;  // no leak: +inf
  }

  // Which of the block's pixels have noise due in the interval, as bits, where its earliest-due bound
  // says some may; the bound is renewed from the pixels not due (the caller lowers it again for the
  // listed ones, whose schedules move on).
  [[gnu::always_inline]] inline std::uint32_t dueBits(int j0, int m, double& block_due) const {
    if (block_due > c.t1_ns) return 0;
    const double* __restrict due = r.due_ns + j0;
    std::uint32_t bits = 0;
    double next = std::numeric_limits<double>::infinity();
#pragma omp simd reduction(| : bits) reduction(min : next)
    for (int k = 0; k < m; ++k) {
      const bool now = due[k] <= c.t1_ns;
      bits |= static_cast<std::uint32_t>(now) << k;
      next = lesser(next, now ? std::numeric_limits<double>::infinity() : due[k]);
    }
    block_due = next;
    return bits;
  }

  // Lists the block's pixels whose bits are set (ascending), with, where asked, their illuminance and
  // input log at t0.
  [[gnu::always_inline]] inline static int list(int j0, std::uint32_t bits, const float* __restrict e0, const float* __restrict x0,
                                                int* __restrict out, float* __restrict e0_out, float* __restrict x0_out) {
    int n = 0;
    for (; bits != 0; bits &= bits - 1, ++n) {
      const int k = __builtin_ctz(bits);
      out[n] = j0 + k;
      if (e0_out) e0_out[n] = e0[k];
      if (x0_out) x0_out[n] = x0[k];
    }
    return n;
  }

  // One block of m pixels from j0, listing its flagged and noisy ones after those listed so far (at).
  // Called with m = kBlock for all but a row's last block, so that every loop is a few full vectors
  // with no remainder. 32 pixels: with 8 or 16 the per-block overhead costs more than the wholly
  // static blocks save.
  template <bool kLowpass>
  [[gnu::always_inline]] inline QuietCounts block(int j0, int m, QuietCounts at) const {
    float* __restrict e0 = r.last_lux + j0, * __restrict x0 = r.x + j0;  // read and written through these alone
    const float* __restrict e1 = r.lux + j0;
    const float* __restrict on = r.threshold_on + j0, * __restrict off = r.threshold_off + j0, * __restrict leak = r.leak_per_ns + j0;
    const double* __restrict due = r.due_ns + j0;
    double* __restrict ref = r.ref + j0, * __restrict ref_time = r.ref_time_ns + j0, * __restrict ready = r.ready_ns + j0;
    double* __restrict settled = r.settled_until_ns + j0;
    float* __restrict y = r.y + j0;
    double& block_settled_until = r.block_settled_until_ns[j0 / kBlock];
    std::uint8_t& bounds_known = r.block_bounds_known[j0 / kBlock];
    double& block_due = r.block_due_ns[j0 / kBlock];
    // Most of a bench frame is black room whose pixels render the same values frame after frame and
    // whose photoreceptors have long settled, their next leak event seconds away: for a block of those
    // there is nothing to step and nothing to write, and only the input to read.
    if (block_settled_until > c.t1_ns) {
      std::int32_t same = 1;
#pragma omp simd reduction(& : same)
      for (int k = 0; k < m; ++k) same &= static_cast<std::int32_t>(e1[k] == e0[k]);
      if (same) return {0, list(j0, dueBits(j0, m, block_due), e0, x0, r.noisy + at.noisy, nullptr, nullptr)};
    }

    float x1[kBlock];
    std::int32_t quiet[kBlock];
    std::int32_t moving[kBlock], pending = 0, changed = 0;
    std::uint32_t moving_bits = 0;
#pragma omp simd reduction(| : changed, moving_bits)
    for (int k = 0; k < m; ++k) {
      const auto differs = static_cast<std::int32_t>(e1[k] != e0[k]);
      moving[k] = differs | static_cast<std::int32_t>(y[k] != x0[k]);
      moving_bits |= static_cast<std::uint32_t>(moving[k]) << k;
      changed |= differs;
    }
    // Resets are pending in a few blocks only (an event in the last frame or so): the others' 8-byte
    // ready times stay unread, an eighth of what a full step streams.
    std::uint8_t& maybe_pending = r.block_resets_maybe_pending[j0 / kBlock];
    if (maybe_pending) {
#pragma omp simd reduction(| : pending)
      for (int k = 0; k < m; ++k) pending |= static_cast<std::int32_t>(ready[k] != kNoReset);
      maybe_pending = static_cast<std::uint8_t>(pending);
    }
    const bool full = pending | (__builtin_popcount(moving_bits) > kSparse);
    const bool any_exact = r.block_always_exact[j0 / kBlock] != 0;
    if (pending) {
      // Refractory pixels (an event in the last frame or so) cost one more exp: only where there are some.
      if (any_exact)
        fullStep<kLowpass, true, true>(j0, m, e0, x0, x1, quiet);
      else
        fullStep<kLowpass, true, false>(j0, m, e0, x0, x1, quiet);
      block_settled_until = kNotSettled, bounds_known = 0;  // which pixels came to rest: a later frame's resting test
    } else if (full) {
      if (any_exact)
        fullStep<kLowpass, false, true>(j0, m, e0, x0, x1, quiet);
      else
        fullStep<kLowpass, false, false>(j0, m, e0, x0, x1, quiet);
      block_settled_until = kNotSettled, bounds_known = 0;
    } else {
      // The resting test needs the reference only where the settled bounds do not already cover the
      // interval (a leak event near, or the block just come to rest), and renews them.
      std::int32_t covered = bounds_known;
#pragma omp simd reduction(& : covered)
      for (int k = 0; k < m; ++k) covered &= moving[k] | static_cast<std::int32_t>(settled[k] > c.t1_ns);
      if (covered) {
#pragma omp simd
        for (int k = 0; k < m; ++k) quiet[k] = 1;
      } else {
#pragma omp simd
        for (int k = 0; k < m; ++k) {
          quiet[k] = restingQuiet(c, y[k], ref[k], ref_time[k], on[k], off[k], leak[k], due[k] == kAlwaysExact);
          // A flagged pixel's state is the exact path's to change: not settled.
          settled[k] = quiet[k] & !moving[k] ? settledUntil(y[k], ref[k], ref_time[k], on[k], off[k], leak[k]) : kNotSettled;
        }
      }
      // A lone changing pixel (a sixth of the default run's blocks have one) is cheaper one by one
      // than a whole block of vectors; the resting test wrote nothing, so it starts from its state.
      for (std::uint32_t bits = moving_bits; bits != 0; bits &= bits - 1) {
        const int k = __builtin_ctz(bits);
        x1[k] = linLog(e1[k], c.dark, c.log_dark);
        quiet[k] = pixelStep<kLowpass, false, true>(j0 + k, e0[k], x0[k], x1[k]);
        settled[k] = kNotSettled;
      }
      if (covered) {
        block_settled_until = kNotSettled;  // a block covered but not idle has a changing pixel
      } else {
        double least = std::numeric_limits<double>::infinity();
#pragma omp simd reduction(min : least)
        for (int k = 0; k < m; ++k) least = lesser(least, settled[k]);
        block_settled_until = least, bounds_known = 1;
      }
    }
    // The listed pixels, with their input at t0, which the update below overwrites.
    std::uint32_t flag_bits = 0;
#pragma omp simd reduction(| : flag_bits)
    for (int k = 0; k < m; ++k) flag_bits |= static_cast<std::uint32_t>(1 - quiet[k]) << k;
    const QuietCounts counts{list(j0, flag_bits, e0, x0, r.flagged + at.flagged, r.flagged_e0 + at.flagged, r.flagged_x0 + at.flagged),
                             list(j0, dueBits(j0, m, block_due) & ~flag_bits, e0, x0, r.noisy + at.noisy, nullptr, nullptr)};
    // The frame's input becomes the last one, where the block stepped it: every pixel after a full
    // step (which takes the input log afresh from the illuminance, and that may differ in the last bit
    // from the value the emulator started with, photoreceptorLogFloat being outside these clones), the
    // lone changing ones else.
    if (full) {
      if (changed) {
#pragma omp simd
        for (int k = 0; k < m; ++k) e0[k] = e1[k];
      }
#pragma omp simd
      for (int k = 0; k < m; ++k) x0[k] = x1[k];
    } else {
      for (std::uint32_t bits = moving_bits; bits != 0; bits &= bits - 1) {
        const int k = __builtin_ctz(bits);
        e0[k] = e1[k], x0[k] = x1[k];
      }
    }
    return counts;
  }
  static constexpr int kBlock = kQuietBlock;
  static_assert(kBlock <= 32, "a block's listed pixels are bits of a 32-bit word");
  static constexpr int kSparse = 2;  // at most this many changing pixels: those one by one
};

template <bool kLowpass>
[[gnu::always_inline]] inline QuietCounts advanceRun(const Kernel& kernel, int n) {
  QuietCounts total;
  for (int j0 = 0; j0 < n; j0 += Kernel::kBlock) {
    // All blocks but a row's last with the constant width, so that it is what the loops see.
    const QuietCounts c =
        j0 + Kernel::kBlock <= n ? kernel.block<kLowpass>(j0, Kernel::kBlock, total) : kernel.block<kLowpass>(j0, n - j0, total);
    total.flagged += c.flagged, total.noisy += c.noisy;
  }
  return total;
}

// Clones for the x86-64 v4 (AVX-512) and v3 (AVX2, FMA) levels, chosen at load time by CPU features;
// the default clone keeps the library runnable anywhere. Each machine always runs the same clone, so
// results stay deterministic there. Everything it calls is inlined into it (a lambda would be
// compiled for the default level only). `omp simd` (-fopenmp-simd: the pragma only, no OpenMP
// runtime) because GCC 12's cost model otherwise keeps the single-precision loops scalar.
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) QuietCounts advance(const QuietFrame& f, const QuietRun& r,
                                                                                                  int n) {
  const Kernel kernel{r,
                      {f.t0_ns, f.t1_ns, static_cast<float>((f.t1_ns - f.t0_ns) * kSecondsPerNs), static_cast<float>(f.t1_ns - f.t0_ns),
                       f.dark_lux, f.log_dark, f.rate_per_lux, f.min_rate, f.max_rate}};
  return f.lowpass ? advanceRun<true>(kernel, n) : advanceRun<false>(kernel, n);
}

}  // namespace

QuietCounts advanceQuietPixels(const QuietFrame& frame, const QuietRun& run, int n) { return advance(frame, run, n); }

float photoreceptorLogFloat(float e, float dark, float log_dark) { return linLog(e, dark, log_dark); }

double photoreceptorLogFast(double e, double dark, double log_dark) { return linLog(e, dark, log_dark); }

}  // namespace leo::eventcam
