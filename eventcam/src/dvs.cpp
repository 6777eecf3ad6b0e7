#include "leo/eventcam/dvs.h"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "leo/core/binary_state.h"
#include "leo/core/error.h"
#include "leo/core/rng.h"
#include "leo/core/time.h"
#include "dvs_quiet_pixels.h"
#include "first_order_crossings.h"

namespace leo::eventcam {
namespace {

// A saved state's held-back events (takeEvents) per pixel at most: far past what 2 · kJitterSigmas
// jitters at any rate a pixel fires at, and a bound on what a corrupt state can make us allocate.
constexpr std::uint64_t kMaxHeldEventsPerPixel = 64;

std::string num(double v) { return fmt::format("{}", v); }

double inversePhotoreceptor(double x, double dark, double log_dark) {  // E from the lin-log response
  return x >= log_dark ? std::exp(x) : dark * (1.0 + x - log_dark);
}

}  // namespace

void DvsOptions::check() const {
  if (width <= 0 || height <= 0 || width > 65535 || height > 65535)
    throw OptionError("width", "a sensor size in 1..65535 pixels", fmt::format("{} x {}", width, height));
  if (!(threshold_on > 0.0)) throw OptionError("threshold_on", "a number > 0", num(threshold_on));
  if (!(threshold_off > 0.0)) throw OptionError("threshold_off", "a number > 0", num(threshold_off));
  if (!(threshold_sigma >= 0.0)) throw OptionError("threshold_sigma", "a number >= 0", num(threshold_sigma));
  if (!(reset_noise_sigma >= 0.0)) throw OptionError("reset_noise_sigma", "a number >= 0", num(reset_noise_sigma));
  if (!(refractory_s >= 0.0)) throw OptionError("refractory_s", "a number >= 0", num(refractory_s));
  if (lowpass_order != 1 && lowpass_order != 2) throw OptionError("lowpass_order", "1 or 2", std::to_string(lowpass_order));
  if (!(cutoff_hz > 0.0)) throw OptionError("cutoff_hz", "a number > 0", num(cutoff_hz));
  if (!(min_cutoff_hz > 0.0 && min_cutoff_hz <= cutoff_hz))
    throw OptionError("min_cutoff_hz", "a number in (0, cutoff_hz]", num(min_cutoff_hz));
  if (!(photodiode_area_um2 > 0.0)) throw OptionError("photodiode_area_um2", "a number > 0", num(photodiode_area_um2));
  if (!(quantum_efficiency > 0.0 && quantum_efficiency <= 1.0))
    throw OptionError("quantum_efficiency", "a number in (0, 1]", num(quantum_efficiency));
  if (!(reference_photocurrent_fa > 0.0)) throw OptionError("reference_photocurrent_fa", "a number > 0", num(reference_photocurrent_fa));
  if (!(dark_current_fa > 0.0)) throw OptionError("dark_current_fa", "a number > 0", num(dark_current_fa));
  if (!(leak_rate_hz >= 0.0)) throw OptionError("leak_rate_hz", "a number >= 0", num(leak_rate_hz));
  if (!(leak_rate_sigma >= 0.0)) throw OptionError("leak_rate_sigma", "a number >= 0", num(leak_rate_sigma));
  if (!(shot_noise_rate_hz >= 0.0)) throw OptionError("shot_noise_rate_hz", "a number >= 0", num(shot_noise_rate_hz));
  if (!(hot_pixel_fraction >= 0.0 && hot_pixel_fraction <= 1.0))
    throw OptionError("hot_pixel_fraction", "a number in [0, 1]", num(hot_pixel_fraction));
  if (!(hot_pixel_rate_hz >= 0.0)) throw OptionError("hot_pixel_rate_hz", "a number >= 0", num(hot_pixel_rate_hz));
  if (!(dead_pixel_fraction >= 0.0 && dead_pixel_fraction <= 1.0))
    throw OptionError("dead_pixel_fraction", "a number in [0, 1]", num(dead_pixel_fraction));
  if (!(latency_s >= 0.0)) throw OptionError("latency_s", "a number >= 0", num(latency_s));
  if (!(jitter_s >= 0.0)) throw OptionError("jitter_s", "a number >= 0", num(jitter_s));
  if (!(max_step_fraction > 0.0 && max_step_fraction <= 1.0))
    throw OptionError("max_step_fraction", "a number in (0, 1]", num(max_step_fraction));
  if (threads < 0) throw OptionError("threads", "an integer >= 0", std::to_string(threads));
}

double photoreceptorLog(double e, double dark) {
  // Log above the dark-current equivalent, its tangent line below: continuous in value and slope,
  // so a pixel in the dark responds linearly instead of diverging to -∞. The double-precision twin of
  // the emulator's own single-precision response (photoreceptorLogFloat).
  return photoreceptorLogFast(e, dark, e >= dark ? 0.0 : std::log(dark));  // log dark only where it is used
}

double lowpassCutoffHz(double e, const DvsOptions& o) {
  return std::clamp(o.cutoff_hz * e / o.referenceIlluminanceLux(), o.min_cutoff_hz, o.cutoff_hz);
}

double shotNoiseRateHz(double e, const DvsOptions& o) {
  return o.shot_noise_rate_hz * o.referenceIlluminanceLux() / (std::max(e, 0.0) + o.referenceIlluminanceLux());
}

DvsEmulator::DvsEmulator(const DvsOptions& options) : options_(options) {
  options_.check();
  reference_lux_ = options_.referenceIlluminanceLux();
  log_reference_ = std::log(reference_lux_);
  log_dark_ = std::log(options_.darkIlluminanceLux());
  fast_tau_s_ = 1.0 / (2.0 * M_PI * options_.cutoff_hz);
  log_slowest_ = photoreceptorLog(reference_lux_ * options_.min_cutoff_hz / options_.cutoff_hz, options_.darkIlluminanceLux());
  const size_t n = static_cast<size_t>(options_.width) * static_cast<size_t>(options_.height);
  pixels_.resize(n);
  row_next_shot_ns_.assign(static_cast<size_t>(options_.height), 0);
  row_shot_draws_.assign(static_cast<size_t>(options_.height), 0);
  for (auto* v : {&ref_, &ref_time_ns_, &due_ns_}) v->assign(n, 0.0);
  ready_ns_.assign(n, kNoReset);
  settled_until_ns_.assign(n, kNotSettled);
  forgetFastPathBounds();
  for (auto* v : {&x_, &y_, &threshold_on_, &threshold_off_, &leak_per_ns_}) v->assign(n, 0.0f);
  for (size_t i = 0; i < n; ++i) {
    RandomSequence rng(options_.seed, RngStream::kDvsPixelParams, i);
    PixelState& p = pixels_[i];
    threshold_on_[i] = static_cast<float>(std::max(0.01, rng.normal(options_.threshold_on, options_.threshold_sigma)));
    threshold_off_[i] = static_cast<float>(std::max(0.01, rng.normal(options_.threshold_off, options_.threshold_sigma)));
    const double s = options_.leak_rate_sigma;
    const double leak_rate_hz = options_.leak_rate_hz * std::exp(s * rng.normal() - 0.5 * s * s);  // mean-preserving log-normal
    // The leak moves the reference by one ON threshold per leak period.
    leak_per_ns_[i] = static_cast<float>(static_cast<double>(threshold_on_[i]) * leak_rate_hz * kSecondsPerNs);
    p.hot = rng.uniform() < options_.hot_pixel_fraction;
    p.dead = rng.uniform() < options_.dead_pixel_fraction;
  }
  // Which blocks hold a pixel the fast path never takes (dueNs: kAlwaysExact), fixed from here on.
  const auto blocks_per_row = static_cast<size_t>((options_.width + kQuietBlock - 1) / kQuietBlock);
  block_always_exact_.assign(blocks_per_row * static_cast<size_t>(options_.height), 0);
  for (size_t i = 0; i < n; ++i)
    if (dueNs(i) == kAlwaysExact) block_always_exact_[blockOf(i)] = 1;
  flagBlocksWithResetsPending();
}

std::size_t DvsEmulator::blockOf(std::size_t i) const {
  const auto width = static_cast<size_t>(options_.width);
  const auto blocks_per_row = (width + kQuietBlock - 1) / kQuietBlock;
  return (i / width) * blocks_per_row + (i % width) / kQuietBlock;
}

void DvsEmulator::flagBlocksWithResetsPending() {
  block_resets_maybe_pending_.assign(block_always_exact_.size(), 0);
  for (size_t i = 0; i < ready_ns_.size(); ++i)
    if (ready_ns_[i] != kNoReset) block_resets_maybe_pending_[blockOf(i)] = 1;
}

double DvsEmulator::dueNs(size_t i) const {
  const PixelState& p = pixels_[i];
  if (p.dead || (options_.lowpass && options_.lowpass_order == 2)) return kAlwaysExact;
  double due = std::numeric_limits<double>::infinity();
  if (p.hot && options_.hot_pixel_rate_hz > 0.0) due = std::min(due, static_cast<double>(p.next_hot_ns));
  return due;
}

void DvsEmulator::forgetFastPathBounds() {
  // Unknown per-block bounds make the fast path read every block's state and derive them anew; the
  // per-pixel settled bounds count only in blocks whose bounds are known.
  const auto blocks = static_cast<size_t>(options_.height) * static_cast<size_t>((options_.width + kQuietBlock - 1) / kQuietBlock);
  block_settled_until_ns_.assign(blocks, kNotSettled);
  block_bounds_known_.assign(blocks, 0);
  block_due_ns_.assign(blocks, kDueUnknown);
}

void DvsEmulator::simulatePixel(size_t i, double x0, double x1, double e0, double e1, std::int64_t t0_ns, std::int64_t t1_ns,
                                std::vector<Event>& out) {
  // Each pixel is touched by exactly one thread.
  PixelState& p = pixels_[i];
  RandomSequence rng(options_.seed, RngStream::kDvsNoise, i, interval_);
  if (p.dead) {
    y_[i] = static_cast<float>(x1);
    p.y1 = ref_[i] = x1;
    ref_time_ns_[i] = static_cast<double>(t1_ns);
    return;
  }
  PixelSpan s{i, x0, x1, e0, e1, t0_ns, t1_ns};
  s.span_ns = static_cast<double>(t1_ns - t0_ns);
  s.y = y_[i];
  s.reset_pending = ready_ns_[i] != kNoReset;
  s.ready_ns = s.reset_pending ? static_cast<std::int64_t>(ready_ns_[i]) : 0;
  // The leak's drift since the reference was last brought forward.
  s.ref = ref_[i] - static_cast<double>(leak_per_ns_[i]) * (static_cast<double>(t0_ns) - ref_time_ns_[i]);
  const bool second_order = options_.lowpass && options_.lowpass_order == 2;
  if (second_order)
    advanceSecondOrderPixel(s, rng, out);
  else
    advanceFirstOrderPixel(s, rng, out);
  ref_[i] = s.ref;
  ref_time_ns_[i] = static_cast<double>(t1_ns);
  // A photoreceptor within 1e-6 log units of its input is at rest: 5e-6 of a threshold, far below
  // what moves a crossing by a nanosecond.
  if (!second_order) p.y1 = s.y;
  if (!s.reset_pending && std::abs(s.y - x1) < 1e-6 && std::abs(p.y1 - x1) < 1e-6) s.y = p.y1 = x1;
  y_[i] = static_cast<float>(s.y);
  ready_ns_[i] = s.reset_pending ? static_cast<double>(s.ready_ns) : kNoReset;
  if (s.reset_pending) block_resets_maybe_pending_[blockOf(i)] = 1;

  emitHotPixelEvents(i, t0_ns, t1_ns, out);
}

void DvsEmulator::advanceFirstOrderPixel(PixelSpan& s, RandomSequence& rng, std::vector<Event>& out) const {
  const DvsOptions& o = options_;
  const double x0 = s.x0, x1 = s.x1;
  const double threshold_on = threshold_on_[s.i], threshold_off = threshold_off_[s.i];
  const double drift_per_s = static_cast<double>(leak_per_ns_[s.i]) * kNsPerSecond;
  // Exact crossings (first_order_crossings.h) over sub-intervals in which the input moves by at
  // most a quarter log unit, each with the time constant of its middle illuminance.
  const int pieces = static_cast<int>(std::clamp(std::ceil(std::abs(x1 - x0) / 0.25), 1.0, 1e6));
  const bool leak_only = x1 == x0 && s.y == x0 && drift_per_s > 0.0;  // nothing but the leak moves d
  DetectorState st{s.y, s.ref, s.reset_pending, s.ready_ns};
  // Where the cutoff is clamped (at or above the reference illuminance, or at or below the one
  // giving min_cutoff_hz) τ is constant, and consecutive pieces there are one exact piece: a glint's
  // edge rising 5 log units in a frame needs the quarter-unit pieces only where τ changes.
  auto zone = [&](int k) {
    const double xa = x0 + static_cast<double>(k) / pieces * (x1 - x0), xb = x0 + static_cast<double>(k + 1) / pieces * (x1 - x0);
    if (!o.lowpass || std::min(xa, xb) >= log_reference_) return 1;
    return std::max(xa, xb) <= log_slowest_ ? -1 : 0;
  };
  for (int k = 0, k_next = 1; k < pieces; k = k_next, k_next = k + 1) {
    if (const int z = pieces > 1 ? zone(k) : 0; z != 0)
      while (k_next < pieces && zone(k_next) == z) ++k_next;
    const double fa = static_cast<double>(k) / pieces, fb = static_cast<double>(k_next) / pieces;
    const double ta = static_cast<double>(s.t0_ns) + fa * s.span_ns, tb = static_cast<double>(s.t0_ns) + fb * s.span_ns;
    FirstOrderInterval piece;
    piece.start_ns = ta;
    piece.duration_s = (tb - ta) * kSecondsPerNs;
    piece.x_start = x0 + fa * (x1 - x0);
    piece.x_end = x0 + fb * (x1 - x0);
    piece.drift_per_s = drift_per_s;
    if (o.lowpass) {
      const double x_mid = 0.5 * (piece.x_start + piece.x_end);
      piece.tau_s = x_mid >= log_reference_
                        ? fast_tau_s_
                        : 1.0 / (2.0 * M_PI * lowpassCutoffHz(inversePhotoreceptor(x_mid, o.darkIlluminanceLux(), log_dark_), o));
    }
    advanceFirstOrder(piece, threshold_on, threshold_off, o.refractory_s, st, [&](double u_s, int polarity) {
      // One Box–Muller pair serves the event's jitter and its reset noise when both are on.
      double unit_jitter = NAN, unit_reset = NAN;
      if (o.jitter_s > 0.0 && o.reset_noise_sigma > 0.0) rng.normalPair(unit_jitter, unit_reset);
      emit(s.i, ta + u_s * kNsPerSecond, polarity, leak_only ? EventLabel::kLeak : EventLabel::kSignal, rng, out, unit_jitter);
      double jump = polarity > 0 ? threshold_on : -threshold_off;
      if (o.reset_noise_sigma > 0.0) jump += (std::isnan(unit_reset) ? rng.normal() : unit_reset) * o.reset_noise_sigma;
      return jump;
    });
  }
  s.y = st.y;
  s.ref = st.ref;
  s.reset_pending = st.reset_pending;
  s.ready_ns = st.ready_ns;
}

int DvsEmulator::secondOrderSteps(const PixelSpan& s) const {
  const DvsOptions& o = options_;
  const double x0 = s.x0, x1 = s.x1;
  const double threshold_on = threshold_on_[s.i], threshold_off = threshold_off_[s.i];
  const double th_min = std::min(threshold_on, threshold_off);
  // Sub-steps: neither the input nor the low-pass output moves by more than max_step_fraction of a
  // threshold in one step. The gap |x - y| never exceeds G = |x0 - y0| + |x1 - x0| during the frame,
  // so y moves by at most G · min(1, h / τ_min), τ_min from the brightest end of the frame: a dim
  // pixel slowly settling after a glint needs a few steps per frame, not G / step.
  const double gap = std::abs(x0 - s.y) + std::abs(x0 - pixels_[s.i].y1) + std::abs(x1 - x0);
  const double y_travel = gap * std::min(1.0, s.span_ns * kSecondsPerNs * 2.0 * M_PI * lowpassCutoffHz(std::max(s.e0, s.e1), o));
  const double travel = std::max(std::abs(x1 - x0), y_travel);
  int steps = static_cast<int>(std::clamp(std::ceil(travel / (o.max_step_fraction * th_min)), 1.0, 1e6));
  // Most pixels of a bench frame cannot fire: the low-pass output stays inside the hull of its
  // start and the input, so when that hull (plus the leak drift) keeps the change detector inside
  // both thresholds, fine sub-steps would only refine the photoreceptor state. Step then by a
  // quarter log unit, enough for the illuminance-dependent time constant.
  const double drift_total = static_cast<double>(leak_per_ns_[s.i]) * s.span_ns;
  if (!s.reset_pending) {
    const double y_lo = std::min({x0, x1, s.y}), y_hi = std::max({x0, x1, s.y});
    if (y_hi - s.ref + drift_total < threshold_on && y_lo - s.ref > -threshold_off)
      steps = static_cast<int>(std::clamp(std::ceil(std::abs(x1 - x0) / 0.25), 1.0, static_cast<double>(steps)));
  }
  return steps;
}

void DvsEmulator::advanceSecondOrderPixel(PixelSpan& s, RandomSequence& rng, std::vector<Event>& out) {
  // Two stages in cascade have no closed-form crossings: sub-steps, the crossing interpolated
  // linearly inside each.
  const double x0 = s.x0, x1 = s.x1;
  const int steps = secondOrderSteps(s);
  const double drift_per_step = static_cast<double>(leak_per_ns_[s.i]) * s.span_ns / steps;
  double fast_decay = -1.0;  // exp(-h / fast_tau_s_) for this frame's step length, once needed
  // While the pixel is refractory it cannot fire, so the sub-steps wholly inside the refractory
  // period are merged into one (the low-pass solution is exact for a linear input over any span),
  // as long as the input moves by at most a quarter log unit in it, enough for τ(E).
  const double dx_step = std::abs(x1 - x0) / steps;
  const int max_merge = dx_step > 0.0 ? static_cast<int>(std::clamp(std::floor(0.25 / dx_step), 1.0, static_cast<double>(steps))) : steps;
  for (int k = 0; k < steps;) {
    int m = 1;
    if (s.reset_pending && max_merge > 1) {
      const double k_ready = std::floor((static_cast<double>(s.ready_ns) - static_cast<double>(s.t0_ns)) / s.span_ns * steps);
      m = static_cast<int>(std::clamp(k_ready - k, 1.0, static_cast<double>(std::min(max_merge, steps - k))));
    }
    SecondOrderStep step;
    step.drift = drift_per_step * m;
    const double fa = static_cast<double>(k) / steps, fb = static_cast<double>(k + m) / steps;
    step.ta = static_cast<double>(s.t0_ns) + fa * s.span_ns, step.tb = static_cast<double>(s.t0_ns) + fb * s.span_ns;
    const double xa = x0 + fa * (x1 - x0), xb = x0 + fb * (x1 - x0);
    step.ya = s.y;
    step.yb = secondOrderPhotoreceptor(pixels_[s.i], xa, xb, s.y, (step.tb - step.ta) * kSecondsPerNs, m == 1, fast_decay);
    s.ref = secondOrderCrossings(s, step, rng, out) - step.drift;
    s.y = step.yb;
    k += m;
  }
}

double DvsEmulator::secondOrderPhotoreceptor(PixelState& p, double xa, double xb, double ya, double h, bool single_step,
                                             double& fast_decay) const {
  if (xa == xb && ya == xa && p.y1 == xa) return xb;  // a settled photoreceptor on a static input stays put
  // Exact solution of τ y' = x - y for x linear over the step, τ from the linear illuminance at the
  // step's middle. Above the reference illuminance the cutoff is at its maximum and, steps being
  // equal, so is the decay over a step: computed once per frame instead of twice per step.
  const double x_mid = 0.5 * (xa + xb);
  double tau, decay;
  if (x_mid >= log_reference_ && single_step) {
    if (fast_decay < 0.0) fast_decay = std::exp(-h / fast_tau_s_);
    tau = fast_tau_s_;
    decay = fast_decay;
  } else {
    tau = 1.0 / (2.0 * M_PI * lowpassCutoffHz(inversePhotoreceptor(x_mid, options_.darkIlluminanceLux(), log_dark_), options_));
    decay = std::exp(-h / tau);
  }
  const double slope = (xb - xa) / h;
  // Two equal stages in cascade: the first the exact first-order step; the second driven by it,
  // whose exponential term is resonant and brings the (h / τ) e^(-h/τ) term.
  const double c1 = p.y1 - xa + slope * tau;
  p.y1 = xb - slope * tau + c1 * decay;
  return xb - 2.0 * slope * tau + (c1 * h / tau + (ya - xa + 2.0 * slope * tau)) * decay;
}

double DvsEmulator::secondOrderCrossings(PixelSpan& s, const SecondOrderStep& step, RandomSequence& rng, std::vector<Event>& out) const {
  const DvsOptions& o = options_;
  const double threshold_on = threshold_on_[s.i], threshold_off = threshold_off_[s.i];
  const double ya = step.ya, yb = step.yb, ta = step.ta, tb = step.tb;
  // d(f) = y(f) - ref(f), linear over the step; leak drifts the reference down (towards ON).
  double ref_a = s.ref;
  const double dslope = (yb - ya) + step.drift;
  const bool input_static = std::abs(yb - ya) < 1e-12;
  double f_lo = 0.0;
  for (;;) {
    if (s.reset_pending) {
      const double f_ready = (static_cast<double>(s.ready_ns) - ta) / (tb - ta);
      if (f_ready > 1.0) break;  // still refractory for the whole step: no events
      // Ready again: re-memorise the reference at that instant.
      const double f_r = std::max(f_lo, f_ready);
      ref_a = ya + f_r * (yb - ya) + f_r * step.drift;
      s.reset_pending = false;
      f_lo = f_r;
    }
    const double d_a = ya - ref_a;  // d at f = 0 for the current reference
    const double d_end = d_a + dslope;
    int polarity = 0;
    double f_c = 0.0;
    if (d_end >= threshold_on) {
      polarity = 1;
      f_c = dslope > 0.0 ? (threshold_on - d_a) / dslope : f_lo;
    } else if (d_end <= -threshold_off) {
      polarity = -1;
      f_c = dslope < 0.0 ? (-threshold_off - d_a) / dslope : f_lo;
    } else {
      break;
    }
    f_c = std::clamp(f_c, f_lo, 1.0);
    const double t_c = ta + f_c * (tb - ta);
    emit(s.i, t_c, polarity, input_static && step.drift > 0.0 ? EventLabel::kLeak : EventLabel::kSignal, rng, out);
    ref_a += polarity > 0 ? threshold_on : -threshold_off;
    if (o.reset_noise_sigma > 0.0) ref_a += rng.normal(0.0, o.reset_noise_sigma);
    if (o.refractory_s > 0.0) {
      s.ready_ns = std::llround(t_c + o.refractory_s * kNsPerSecond);
      s.reset_pending = true;
    }
    f_lo = f_c;
  }
  return ref_a;
}

void DvsEmulator::emit(size_t i, double t_ns, int polarity, EventLabel label, RandomSequence& rng, std::vector<Event>& out,
                       double unit_jitter) const {
  const DvsOptions& o = options_;
  double t = t_ns + o.latency_s * kNsPerSecond;
  if (o.jitter_s > 0.0)
    t += std::clamp(std::isnan(unit_jitter) ? rng.normal() : unit_jitter, -kJitterSigmas, kJitterSigmas) * o.jitter_s * kNsPerSecond;
  out.push_back({std::max<std::int64_t>(0, std::llround(t)), static_cast<std::uint16_t>(i % static_cast<size_t>(o.width)),
                 static_cast<std::uint16_t>(i / static_cast<size_t>(o.width)), static_cast<std::int8_t>(polarity), label});
}

void DvsEmulator::emitHotPixelEvents(size_t i, std::int64_t t0_ns, std::int64_t t1_ns, std::vector<Event>& out) {
  PixelState& p = pixels_[i];
  const DvsOptions& o = options_;
  while (p.hot && o.hot_pixel_rate_hz > 0.0 && p.next_hot_ns <= t1_ns) {
    RandomSequence draw(o.seed, RngStream::kDvsNoise, i, (std::uint64_t{1} << 63) + p.hot_draws++);
    if (p.next_hot_ns > t0_ns) emit(i, static_cast<double>(p.next_hot_ns), 1, EventLabel::kHot, draw, out, 0.0);
    p.next_hot_ns += std::max<std::int64_t>(1, secondsToNs(draw.exponential(o.hot_pixel_rate_hz)));
  }
  due_ns_[i] = dueNs(i);
}

double DvsEmulator::rowShotRateHz() const { return options_.shot_noise_rate_hz * options_.width; }

void DvsEmulator::emitRowShotNoise(int row, const float* e0, const float* e1, std::int64_t t0_ns, std::int64_t t1_ns,
                                   std::vector<Event>& out) {
  const DvsOptions& o = options_;
  const double row_rate = rowShotRateHz();
  if (!(row_rate > 0.0)) return;
  const double span_ns = static_cast<double>(t1_ns - t0_ns);
  const bool any_dead = o.dead_pixel_fraction > 0.0;  // else no pixel's state is touched (a cache miss each)
  std::int64_t& next_ns = row_next_shot_ns_[static_cast<size_t>(row)];
  std::uint64_t& draws = row_shot_draws_[static_cast<size_t>(row)];
  const size_t i0 = index(0, row);
  while (next_ns <= t1_ns) {
    // One Philox block a draw: the pixel, the thinning, the polarity, the gap to the next. i2 = 1
    // keeps the rows' streams apart from the pixels'.
    RandomSequence draw(o.seed, RngStream::kDvsNoise, static_cast<std::uint64_t>(row), draws++, 1);
    const auto col = static_cast<size_t>(draw.uniformInt(static_cast<std::uint64_t>(o.width)));
    const double f = std::clamp(static_cast<double>(next_ns - t0_ns) / span_ns, 0.0, 1.0);
    const double e = std::max(0.0, static_cast<double>(e0[col]) + f * (static_cast<double>(e1[col]) - static_cast<double>(e0[col])));
    // Kept with probability shotNoiseRateHz(e) / shotNoiseRateHz(0) = I_ref / (e + I_ref).
    const bool fires = draw.uniform() * (e + reference_lux_) < reference_lux_;
    const int polarity = draw.uniform() < 0.5 ? 1 : -1;
    // No timing jitter on a Poisson process's events (shifted by independent jitter it is the same
    // Poisson process); a dead pixel fires nothing.
    if (next_ns > t0_ns && fires && !(any_dead && pixels_[i0 + col].dead))
      emit(i0 + col, static_cast<double>(next_ns), polarity, EventLabel::kShot, draw, out, 0.0);
    next_ns += std::max<std::int64_t>(1, secondsToNs(draw.exponential(row_rate)));
  }
}

void DvsEmulator::initialiseFromFirstFrame(const std::vector<float>& lux, std::int64_t t_ns) {
  for (size_t i = 0; i < pixels_.size(); ++i) {
    PixelState& p = pixels_[i];
    x_[i] = y_[i] = photoreceptorLogFloat(lux[i], static_cast<float>(options_.darkIlluminanceLux()), static_cast<float>(log_dark_));
    p.y1 = y_[i];
    // A random initial leak phase: the reference sits anywhere in the leak cycle.
    RandomSequence rng(options_.seed, RngStream::kDvsPixelParams, i, 1);
    const double y0 = y_[i];
    ref_[i] = leak_per_ns_[i] > 0.0f ? y0 - rng.uniform() * static_cast<double>(threshold_on_[i]) : y0;
    // First scheduled noise events, counted from the first frame.
    p.next_hot_ns = options_.hot_pixel_rate_hz > 0.0
                        ? t_ns + std::max<std::int64_t>(1, secondsToNs(rng.exponential(options_.hot_pixel_rate_hz)))
                        : t_ns;
    ref_time_ns_[i] = static_cast<double>(t_ns);
    due_ns_[i] = dueNs(i);
  }
  const double row_rate = rowShotRateHz();
  for (int row = 0; row < options_.height; ++row) {
    RandomSequence rng(options_.seed, RngStream::kDvsPixelParams, static_cast<std::uint64_t>(row), 2, 1);
    row_next_shot_ns_[static_cast<size_t>(row)] =
        row_rate > 0.0 ? t_ns + std::max<std::int64_t>(1, secondsToNs(rng.exponential(row_rate))) : t_ns;
  }
  last_frame_ = lux;
  last_t_ns_ = t_ns;
  initialised_ = true;
}

QuietRun DvsEmulator::quietRunOfRow(int row, const std::vector<float>& lux) {
  const size_t i0 = index(0, row);
  const auto blocks_per_row = block_bounds_known_.size() / static_cast<size_t>(options_.height);
  const size_t b0 = static_cast<size_t>(row) * blocks_per_row;
  QuietRun run;
  run.lux = lux.data() + i0;
  run.last_lux = last_frame_.data() + i0;
  run.y = y_.data() + i0;
  run.ref = ref_.data() + i0;
  run.ref_time_ns = ref_time_ns_.data() + i0;
  run.ready_ns = ready_ns_.data() + i0;
  run.threshold_on = threshold_on_.data() + i0;
  run.threshold_off = threshold_off_.data() + i0;
  run.leak_per_ns = leak_per_ns_.data() + i0;
  run.due_ns = due_ns_.data() + i0;
  run.settled_until_ns = settled_until_ns_.data() + i0;
  run.block_settled_until_ns = block_settled_until_ns_.data() + b0;
  run.block_bounds_known = block_bounds_known_.data() + b0;
  run.block_due_ns = block_due_ns_.data() + b0;
  run.block_always_exact = block_always_exact_.data() + b0;
  run.block_resets_maybe_pending = block_resets_maybe_pending_.data() + b0;
  run.x = x_.data() + i0;
  run.flagged = flagged_.data() + i0;
  run.flagged_e0 = flagged_e0_.data() + i0;
  run.flagged_x0 = flagged_x0_.data() + i0;
  run.noisy = noisy_.data() + i0;
  return run;
}

void DvsEmulator::simulateRow(int row, const QuietFrame& frame, const std::vector<float>& lux, std::int64_t t_ns) {
  auto& out = row_events_[static_cast<size_t>(row)];
  out.clear();
  const size_t i0 = index(0, row);
  QuietRun run = quietRunOfRow(row, lux);
  // The kernel brings the row's last frame forward in place, and shot noise wants it at random
  // columns: drawn before the kernel, each draw missed the cache once or twice (half of shot noise's
  // time), for lines the kernel then streams in anyway. A sequential copy first, and the draws after.
  thread_local std::vector<float> last_lux_of_row;
  last_lux_of_row.assign(run.last_lux, run.last_lux + options_.width);
  const int* const flagged = run.flagged;
  const int* const noisy = run.noisy;
  const QuietCounts listed = advanceQuietPixels(frame, run, options_.width);
  emitRowShotNoise(row, last_lux_of_row.data(), run.lux, last_t_ns_, t_ns, out);  // first in the row's events, as they were
  // The exact path's first touch of a pixel's PixelState is a cache miss (they are scattered
  // through a 5 MB array); fetching the row's listed ones first overlaps the misses.
  for (int k = 0; k < listed.flagged; ++k) __builtin_prefetch(&pixels_[i0 + static_cast<size_t>(flagged[k])]);
  for (int k = 0; k < listed.noisy; ++k) __builtin_prefetch(&pixels_[i0 + static_cast<size_t>(noisy[k])]);
  // Both move a pixel's noise schedule on; its block's earliest-due bound follows.
  auto lowerBlockDue = [&](int col) {
    double& due = run.block_due_ns[col / kQuietBlock];
    due = std::min(due, due_ns_[i0 + static_cast<size_t>(col)]);
  };
  for (int k = 0; k < listed.flagged; ++k) {
    const auto col = static_cast<size_t>(flagged[k]);
    simulatePixel(i0 + col, run.flagged_x0[k], x_[i0 + col], run.flagged_e0[k], lux[i0 + col], last_t_ns_, t_ns, out);
    lowerBlockDue(flagged[k]);
  }
  for (int k = 0; k < listed.noisy; ++k) {
    emitHotPixelEvents(i0 + static_cast<size_t>(noisy[k]), last_t_ns_, t_ns, out);
    lowerBlockDue(noisy[k]);
  }
}

void DvsEmulator::addFrame(const std::vector<float>& lux, std::int64_t t_ns) {
  if (lux.size() != pixels_.size())
    throw InputError(fmt::format("frame has {} pixels, the sensor {} x {}", lux.size(), options_.width, options_.height));
  if (!initialised_) {
    initialiseFromFirstFrame(lux, t_ns);
    return;
  }
  if (t_ns <= last_t_ns_) throw InputError(fmt::format("frame time {} ns is not after the previous frame's {} ns", t_ns, last_t_ns_));
  const int rows = options_.height;
  row_events_.resize(static_cast<size_t>(rows));
  QuietFrame frame;
  frame.t0_ns = static_cast<double>(last_t_ns_);
  frame.t1_ns = static_cast<double>(t_ns);
  frame.dark_lux = static_cast<float>(options_.darkIlluminanceLux());
  frame.log_dark = static_cast<float>(log_dark_);
  frame.lowpass = options_.lowpass;
  frame.rate_per_lux = static_cast<float>(2.0 * M_PI * options_.cutoff_hz / reference_lux_);
  frame.min_rate = static_cast<float>(2.0 * M_PI * options_.min_cutoff_hz);
  frame.max_rate = static_cast<float>(2.0 * M_PI * options_.cutoff_hz);
  for (auto* v : {&flagged_, &noisy_}) v->resize(pixels_.size());
  for (auto* v : {&flagged_e0_, &flagged_x0_}) v->resize(pixels_.size());
  // Chunks of 8 rows, split no further: with the automatic partitioner's smaller pieces the threads
  // took neighbouring rows, whose per-block bounds and flags share cache lines (at 2 threads the rows
  // took 12 % longer).
  auto simulateRows = [&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, rows, 8),
        [&](const tbb::blocked_range<int>& r) {
          for (int row = r.begin(); row < r.end(); ++row) simulateRow(row, frame, lux, t_ns);
        },
        tbb::simple_partitioner());
  };
  const size_t first_new = pending_.size();
  // The frame's events into eventBefore order: one sort of the rows' events (sorted in parallel
  // halves and merged, they took longer than this sort alone).
  auto sortFrameEvents = [&] {
    size_t frame_events = 0;
    for (const auto& row : row_events_) frame_events += row.size();
    pending_.reserve(first_new + frame_events);  // one allocation (takeEvents hands the buffer away)
    for (auto& row : row_events_) pending_.insert(pending_.end(), row.begin(), row.end());
    sorter_.sort(pending_.data() + first_new, pending_.data() + pending_.size());
  };
  if (options_.threads > 0) {
    // One arena for the emulator's life: making one per frame costs more than a quiet frame.
    if (!arena_) arena_ = std::make_unique<tbb::task_arena>(options_.threads);
    arena_->execute([&] {
      simulateRows();
      sortFrameEvents();
    });
  } else {
    simulateRows();
    sortFrameEvents();
  }
  std::inplace_merge(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(first_new), pending_.end(), eventBefore);
  last_t_ns_ = t_ns;
  ++interval_;
}

void DvsEmulator::writeState(std::ostream& out) const {
  StateWriter w(out);
  // Everything a step reads, the fast path's bounds and input logs too: derived anew they are not
  // the same bits (x_ from the vector clone's log, not the scalar one; a block with unknown bounds
  // takes the resting test where a known one skips it), and a resumed run would drift from an
  // uninterrupted one by a few nanoseconds in a few events.
  w.tag("LEODVS09");
  w.value(initialised_);
  w.value(last_t_ns_);
  w.value(interval_);
  w.vector(last_frame_);
  w.vector(pixels_);
  w.vector(row_next_shot_ns_);
  w.vector(row_shot_draws_);
  w.vector(x_);
  w.vector(y_);
  for (const auto* v : {&ref_, &ref_time_ns_, &ready_ns_, &settled_until_ns_, &block_settled_until_ns_, &block_due_ns_}) w.vector(*v);
  w.vector(block_bounds_known_);
  w.value(static_cast<std::uint64_t>(pending_.size()));  // the events takeEvents held back
  w.vector(pending_);
}

void DvsEmulator::readState(std::istream& in, const std::string& what) {
  StateReader r(in, what);
  r.tag("LEODVS09");
  initialised_ = r.value<bool>();
  last_t_ns_ = r.value<std::int64_t>();
  interval_ = r.value<std::uint64_t>();
  last_frame_ = r.vector<float>(initialised_ ? pixels_.size() : 0);
  pixels_ = r.vector<PixelState>(pixels_.size());
  row_next_shot_ns_ = r.vector<std::int64_t>(row_next_shot_ns_.size());
  row_shot_draws_ = r.vector<std::uint64_t>(row_shot_draws_.size());
  x_ = r.vector<float>(pixels_.size());
  y_ = r.vector<float>(pixels_.size());
  for (auto* v : {&ref_, &ref_time_ns_, &ready_ns_, &settled_until_ns_}) *v = r.vector<double>(pixels_.size());
  const size_t blocks = block_settled_until_ns_.size();
  for (auto* v : {&block_settled_until_ns_, &block_due_ns_}) *v = r.vector<double>(blocks);
  block_bounds_known_ = r.vector<std::uint8_t>(blocks);
  for (size_t i = 0; i < pixels_.size(); ++i) due_ns_[i] = dueNs(i);  // a function of the pixel state
  flagBlocksWithResetsPending();
  const auto held = r.value<std::uint64_t>();
  if (held > pixels_.size() * kMaxHeldEventsPerPixel) throw InputError(what + ": a DVS state holding " + std::to_string(held) + " events");
  pending_ = r.vector<Event>(static_cast<std::size_t>(held));
}

EventStream DvsEmulator::takeEvents() {
  EventStream out;
  if (options_.jitter_s <= 0.0) {
    out.swap(pending_);
    return out;
  }
  // Jitter moves an event up to kJitterSigmas σ either way, so the next frame's events (their
  // crossings after last_t_ns_) may land before this frame's latest: those stay until they cannot.
  const std::int64_t horizon_ns = last_t_ns_ + secondsToNs(options_.latency_s - kJitterSigmas * options_.jitter_s);
  const auto final_end =
      std::partition_point(pending_.begin(), pending_.end(), [horizon_ns](const Event& e) { return e.t_ns < horizon_ns; });
  out.assign(pending_.begin(), final_end);
  pending_.erase(pending_.begin(), final_end);
  return out;
}

EventStream DvsEmulator::flushEvents() {
  EventStream out;
  out.swap(pending_);
  return out;
}

}  // namespace leo::eventcam
