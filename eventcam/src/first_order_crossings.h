#pragma once
// Exact threshold crossings of a first-order photoreceptor over an interval with linear input.
//
// With x(u) = xa + s u and a constant time constant τ, τ y' = x - y has the solution
//   y(u) = xa + s u - s τ + (ya - xa + s τ) e^(-u/τ),
// and with the leak lowering the reference at r per second the change detector sees
//   d(u) = y(u) - ref(u) = α + β u + γ e^(-u/τ),   β = s + r,
// convex or concave in u (the sign of γ), so [u_lo, H] splits at d's one stationary point into at
// most two monotone pieces and the first crossing of +θ_on or -θ_off is found by a safeguarded Newton
// iteration on the first piece that reaches a threshold. No sub-steps, and every timestamp is the
// crossing of the exponential itself (to 1e-12 s), not of a piecewise-linear approximation of it.
// Without a low-pass (τ = 0) y follows x and d is linear.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "leo/core/time.h"

namespace leo::eventcam {

struct FirstOrderInterval {
  double start_ns = 0.0;  // absolute, for the refractory period's end
  double duration_s = 0.0;
  double x_start = 0.0, x_end = 0.0;  // input log intensity at the ends (linear between)
  double tau_s = 0.0;                 // 0: no low-pass
  double drift_per_s = 0.0;           // leak: the reference falls at this rate (log units / s)
};

// The change detector's state, carried from interval to interval.
struct DetectorState {
  double y = 0.0;              // photoreceptor output
  double ref = 0.0;            // reference, at the interval's start on entry and its end on return
  bool reset_pending = false;  // refractory: the reference is re-memorised at ready_ns
  // In whole nanoseconds, as stored between frames, so that where frames fall cannot move it.
  std::int64_t ready_ns = 0;
};

namespace detail {

// d(u) = α + β u + γ e^(-u/τ) (γ = 0 without a low-pass), with its slope from the same exponential.
struct DetectorCurve {
  double alpha, beta, gamma, tau;
  // d(u) where e^(-u/τ) is already known.
  double value(double u, double decay) const { return alpha + beta * u + gamma * decay; }
  double value(double u) const { return tau > 0.0 ? value(u, std::exp(-u / tau)) : alpha + beta * u; }
  void valueAndSlope(double u, double& v, double& dv) const {
    const double e = tau > 0.0 ? std::exp(-u / tau) : 0.0;
    v = value(u, e);
    dv = tau > 0.0 ? beta - gamma / tau * e : beta;
  }
  // Where d = level on [a, b], d monotone there and d(a), d(b) on either side of the level: Newton
  // from the root of the exponential term alone (exact for a static input without leak), kept inside
  // the shrinking bracket (bisection when a step would leave it), until a step is under 1e-13 s.
  double root(double level, double a, double b, bool rising) const {
    double u = 0.5 * (a + b);
    if (tau > 0.0 && gamma != 0.0) {
      const double q = (level - alpha - beta * u) / gamma;
      if (q > 0.0) u = std::clamp(-tau * std::log(q), a, b);
    } else if (beta != 0.0) {
      return std::clamp((level - alpha) / beta, a, b);  // linear: exact
    }
    for (int it = 0; it < 100; ++it) {
      double f, df;
      valueAndSlope(u, f, df);
      f -= level;
      if (f == 0.0) return u;
      if ((f < 0.0) == rising)
        a = u;
      else
        b = u;
      double next = df != 0.0 ? u - f / df : 0.5 * (a + b);
      if (!(next >= a && next <= b)) next = 0.5 * (a + b);
      if (std::abs(next - u) < 1e-13 || b - a < 1e-13) return next;
      u = next;
    }
    return u;
  }
};

}  // namespace detail

// Advances the detector over one interval; on_event(u_s, polarity) is called for every crossing in
// time order and returns the reference's jump (the polarity's threshold, plus any reset noise).
template <typename OnEvent>
void advanceFirstOrder(const FirstOrderInterval& in, double threshold_on, double threshold_off, double refractory_s, DetectorState& st,
                       OnEvent&& on_event) {
  const double H = in.duration_s, r = in.drift_per_s, tau = in.tau_s, xa = in.x_start;
  const double s = H > 0.0 ? (in.x_end - xa) / H : 0.0;
  // y(u) = xa + s (u - τ) + γ e^(-u/τ); the reference falls at r from its value ref_at at u_ref.
  const double gamma = tau > 0.0 ? st.y - xa + s * tau : 0.0;
  auto y = [&](double u, double decay) { return tau > 0.0 ? xa + s * (u - tau) + gamma * decay : xa + s * u; };  // decay = e^(-u/τ)
  double ref_at = st.ref, u_ref = 0.0, u_lo = 0.0;
  auto curve = [&] { return detail::DetectorCurve{xa - (tau > 0.0 ? s * tau : 0.0) - ref_at - r * u_ref, s + r, gamma, tau}; };
  // d's stationary point, where y' = -r: e^(-u/τ) = (s + r) τ / γ (the same for every reference).
  double u_star = -1.0, decay_star = 0.0;
  if (tau > 0.0 && gamma != 0.0) {
    const double q = (s + r) * tau / gamma;
    if (q > 0.0) u_star = -tau * std::log(q), decay_star = q;
  }
  // e^(-u/τ) at the points where it is known without an exp: the start, the stationary point, the end.
  const double decay_end = tau > 0.0 ? std::exp(-H / tau) : 0.0;
  auto valueAt = [&](const detail::DetectorCurve& d, double u) {
    if (tau <= 0.0) return d.value(u, 0.0);
    if (u == 0.0) return d.value(u, 1.0);
    if (u == H) return d.value(u, decay_end);
    if (u == u_star) return d.value(u, decay_star);
    return d.value(u);
  };
  for (int guard = 0; guard < 1000000; ++guard) {
    if (st.reset_pending) {
      const double ready_s = (static_cast<double>(st.ready_ns) - in.start_ns) * kSecondsPerNs;
      if (ready_s > H) break;  // refractory for the rest of the interval
      u_lo = std::max(u_lo, ready_s);
      ref_at = y(u_lo, tau > 0.0 ? std::exp(-u_lo / tau) : 0.0), u_ref = u_lo;  // re-memorised when ready: d = 0
      st.reset_pending = false;
    }
    const detail::DetectorCurve d = curve();
    // The first piece (u_lo..u_star, u_star..H) on which d reaches a threshold.
    double u_c = -1.0;
    int polarity = 0;
    double a = u_lo;
    const double da = valueAt(d, a);
    if (da >= threshold_on)
      u_c = a, polarity = 1;
    else if (da <= -threshold_off)
      u_c = a, polarity = -1;
    for (int piece = 0; piece < 2 && polarity == 0; ++piece) {
      const double b = piece == 0 && u_star > a && u_star < H ? u_star : H;
      const double db = valueAt(d, b);
      if (db >= threshold_on) {
        u_c = d.root(threshold_on, a, b, true), polarity = 1;
      } else if (db <= -threshold_off) {
        u_c = d.root(-threshold_off, a, b, false), polarity = -1;
      }
      if (b >= H) break;
      a = b;
    }
    if (polarity == 0) break;
    const double ref_c = ref_at - r * (u_c - u_ref);
    ref_at = ref_c + on_event(u_c, polarity), u_ref = u_c, u_lo = u_c;
    if (refractory_s > 0.0) st.reset_pending = true, st.ready_ns = std::llround(in.start_ns + (u_c + refractory_s) * kNsPerSecond);
  }
  st.ref = ref_at - r * (H - u_ref);
  st.y = y(H, decay_end);
}

}  // namespace leo::eventcam
