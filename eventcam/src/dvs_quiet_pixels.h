#pragma once
// The DVS emulator's fast path: one frame interval for a run of pixels that cannot fire in it. Most
// pixels of a rendered sequence change a little every frame (Monte Carlo noise, slow motion) yet stay
// inside both thresholds; for them the interval is one exact low-pass step with no events, no random
// draws and no sub-steps, done over structure-of-arrays state in a loop the compiler vectorises. A
// pixel that might fire, is refractory, has noise due, or moves by more than a quarter log unit is
// flagged for the exact per-pixel path instead, which gives the same result for a quiet pixel.
#include <cstdint>

namespace leo::eventcam {

struct QuietFrame {
  double t0_ns = 0.0, t1_ns = 0.0;  // the interval (ns as doubles: exact below 2^53 ns, 104 days)
  double dark_lux = 0.05, log_dark = 0.0;
  bool lowpass = true;
  double rate_per_lux = 0.0;        // 2π · cutoff_hz / reference illuminance (rad/s per lux)
  double min_rate = 0.0, max_rate = 0.0;  // 2π · min_cutoff_hz and 2π · cutoff_hz (rad/s)
};

// One run of n consecutive pixels; every pointer is offset to the run's first pixel.
struct QuietRun {
  const float* lux = nullptr;       // this frame (sensor-plane lux)
  const float* last_lux = nullptr;  // the previous frame
  double* y = nullptr;              // photoreceptor output (updated when quiet)
  const double* ref = nullptr;      // change-detector reference at ref_time_ns
  const double* ref_time_ns = nullptr;
  // Fixed per-pixel parameters in single precision: a quarter less memory to stream each frame,
  // and a threshold of 0.2 ± 6e-9 is still far finer than any mismatch it models.
  const float* threshold_on = nullptr;
  const float* threshold_off = nullptr;
  const float* leak_per_ns = nullptr;   // reference drift towards ON, log units per ns
  const double* due_ns = nullptr;       // the pixel needs the exact path for any interval ending at or after this
  // Out: the input log intensity at both ends, for the exact path. Recomputed from the frames
  // rather than kept per pixel: two logs cost less than streaming another array through memory.
  double* x0 = nullptr;
  double* x1 = nullptr;
  // Out: 1 where the exact path must run. 64-bit like the state, so the loop writing it runs 8
  // pixels per AVX-512 vector (bytes would make GCC unroll to 64 and pay a long scalar remainder).
  std::int64_t* needs_exact = nullptr;
};

// Advances the quiet pixels of the run over [t0, t1] and flags the rest. Returns how many it flagged.
int advanceQuietPixels(const QuietFrame& frame, const QuietRun& run, int n);

// The photoreceptor's lin-log response computed with the same arithmetic as the fast path, so that a
// pixel's input log is identical whichever path computed it.
double photoreceptorLogFast(double illuminance_lux, double dark_lux, double log_dark);

}  // namespace leo::eventcam
