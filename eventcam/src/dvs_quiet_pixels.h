#pragma once
// The DVS emulator's fast path: one frame interval for a run of pixels that cannot fire in it. Most
// pixels of a rendered sequence change a little every frame (Monte Carlo noise, slow motion) yet stay
// inside both thresholds; for them the interval is one exact low-pass step with no events, no random
// draws and no sub-steps, done over structure-of-arrays state in a loop the compiler vectorises. A
// refractory pixel is quiet until it becomes ready, and where that falls in a quiet interval its
// reference is re-memorised here. A pixel that might fire or moves by more than a quarter log unit is
// flagged for the exact per-pixel path instead, which gives the same events for a quiet pixel. A
// quiet hot pixel with an event due is listed too: those events move neither its photoreceptor nor
// its reference, so it needs only its schedule, not the exact path (shot noise is the emulator's,
// one process per row, and needs no pixel's schedule). Blocks of
// pixels whose input repeats the last frame's and whose photoreceptors have settled (a quarter of a
// bench frame: the black room renders the same values frame after frame) take no log, exp or
// low-pass step; a settled pixel also keeps a bound on when the leak can next fire it, so that a
// block of them is skipped, reading only its input, until its earliest leak event comes within the
// interval.
//
// The photoreceptor's input and output are single precision here and in the emulator's state: 16
// pixels per AVX-512 vector instead of 8, and half the memory to stream. A log intensity of 10 is then
// held to 1e-6, five millionths of a threshold; the change detector's reference, which integrates the
// leak and every event's jump, stays double. Where float rounding could matter, a pixel within 1e-5
// of a threshold, the exact path decides.
#include <cstdint>
#include <limits>

namespace leo::eventcam {

// The emulator's per-pixel sentinels, shared by both paths.
constexpr double kNoReset = -std::numeric_limits<double>::infinity();      // ready_ns of a pixel with no reset pending
constexpr double kAlwaysExact = -std::numeric_limits<double>::infinity();  // due_ns of one the fast path never takes
constexpr double kNotSettled = -std::numeric_limits<double>::infinity();   // settled_until_ns of one not known to be at rest
constexpr double kDueUnknown = -std::numeric_limits<double>::infinity();   // block_due_ns of a block whose schedules must be read

// The fast path takes pixels in blocks of this many along a row (a row's last block may be shorter).
constexpr int kQuietBlock = 32;

struct QuietFrame {
  double t0_ns = 0.0, t1_ns = 0.0;  // the interval (ns as doubles: exact below 2^53 ns, 104 days)
  float dark_lux = 0.05f, log_dark = 0.0f;
  bool lowpass = true;
  float rate_per_lux = 0.0f;               // 2π · cutoff_hz / reference illuminance (rad/s per lux)
  float min_rate = 0.0f, max_rate = 0.0f;  // 2π · min_cutoff_hz and 2π · cutoff_hz (rad/s)
};

// One run of n consecutive pixels; every pointer is offset to the run's first pixel.
struct QuietRun {
  const float* lux = nullptr;  // this frame (sensor-plane lux)
  // The previous frame, and the input log intensity at t0 (the lin-log response to it): both brought
  // forward to this frame's here, in place, so that a block whose input repeats costs no writes.
  float* last_lux = nullptr;
  float* x = nullptr;
  float* y = nullptr;  // photoreceptor output (updated when quiet)
  // The change-detector reference at ref_time_ns, and when a reset is pending the end of the
  // refractory period (-inf: none): re-memorised here when the pixel becomes ready in a quiet interval.
  double* ref = nullptr;
  double* ref_time_ns = nullptr;
  double* ready_ns = nullptr;
  const float* threshold_on = nullptr;
  const float* threshold_off = nullptr;
  const float* leak_per_ns = nullptr;  // reference drift towards ON, log units per ns
  // The next scheduled noise event (listed in `noisy` for an interval ending at or after it); -inf:
  // the pixel always takes the exact path (dead, second-order low-pass).
  const double* due_ns = nullptr;
  // Per block of the run: whether any of its pixels always takes the exact path (fixed for the
  // emulator's life: dead pixels, or every pixel under a second-order low-pass).
  const std::uint8_t* block_always_exact = nullptr;
  // Per block: whether a pixel of it may have a reset pending (ready_ns finite). Only a flagged
  // block's ready_ns are read; the flag is cleared where none is.
  std::uint8_t* block_resets_maybe_pending = nullptr;
  // Until when a pixel at rest (output on its input, no reset pending) stays inside both thresholds
  // on an unchanged input, the leak drifting its reference; kNotSettled: not at rest. Kept here, and
  // up to date in a block whose bounds are known.
  double* settled_until_ns = nullptr;
  // Per block of the run: the least of its pixels' settled bounds, and whether they are up to date
  // (not after a full step), so that a block of settled pixels on an unchanged input costs no more
  // than reading that input.
  double* block_settled_until_ns = nullptr;
  std::uint8_t* block_bounds_known = nullptr;
  // Per block: no pixel of it has noise due before this (renewed here whenever the block's schedules
  // are read; the caller lowers it to the new due time of each pixel it runs).
  double* block_due_ns = nullptr;
  // Out: the offsets (from the run's start) of the pixels the exact path must run, in order, with
  // their illuminance and input log at t0 (their values at t1 are in lux and x on return); and of
  // the quiet ones with a hot pixel's event due.
  int* flagged = nullptr;
  float* flagged_e0 = nullptr;
  float* flagged_x0 = nullptr;
  int* noisy = nullptr;
};

struct QuietCounts {
  int flagged = 0, noisy = 0;
};

// Advances the quiet pixels of the run over [t0, t1] and lists the rest and the noisy ones.
QuietCounts advanceQuietPixels(const QuietFrame& frame, const QuietRun& run, int n);

// The photoreceptor's lin-log response computed with the same arithmetic as the fast path, so that a
// pixel's input log is identical whichever path computed it.
float photoreceptorLogFloat(float illuminance_lux, float dark_lux, float log_dark);
// The same response in double precision, for callers outside the emulator's per-pixel state.
double photoreceptorLogFast(double illuminance_lux, double dark_lux, double log_dark);

}  // namespace leo::eventcam
