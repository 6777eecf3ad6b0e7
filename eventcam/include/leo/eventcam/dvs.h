#pragma once
// The DVS pixel array of a DAVIS 346: log photoreceptor with a linear–log transition, an optional
// first-order low-pass whose cutoff scales with the pixel's linear illuminance (updated with the exact
// exponential solution; optionally two stages in cascade), per-pixel ON/OFF thresholds, refractory
// period, leak, shot noise, hot and dead pixels, latency and jitter. Input: sensor-plane illuminance
// frames with timestamps. Between two frames the log intensity is interpolated linearly in time, and
// every crossing gets its own timestamp (no shared per-frame "pillars", v2e's fault): for the
// first-order photoreceptor the crossing of the exact exponential solution itself
// (src/first_order_crossings.h), for the cascade the linear interpolation inside sub-steps of at most
// max_step_fraction of a threshold. Pixels that provably cannot fire in a frame take one vectorised
// exact low-pass step instead (src/dvs_quiet_pixels.h). Deterministic for a seed whatever the thread
// count.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <tbb/task_arena.h>

#include "leo/eventcam/event.h"
#include "leo/eventcam/event_sort.h"
#include "leo/eventcam/photodiode.h"

namespace leo {
class RandomSequence;
}

namespace leo::eventcam {
struct QuietFrame;  // dvs_quiet_pixels.h: the fast path over a row's quiet pixels
struct QuietRun;

struct DvsOptions {
  int width = 346, height = 260;
  double threshold_on = 0.2, threshold_off = 0.2;  // natural-log contrast (v2e defaults)
  double threshold_sigma = 0.03;                   // per-pixel mismatch, drawn once
  double reset_noise_sigma = 0.0;                  // added to the reference at each event
  double refractory_s = 0.5e-3;
  bool lowpass = true;
  int lowpass_order = 1;       // 2: two equal first-order stages in cascade
  double cutoff_hz = 300.0;    // at and above reference_photocurrent_fa
  double min_cutoff_hz = 1.0;  // the photoreceptor never freezes completely
  // The photodiode (photodiode.h): the DAVIS's DVS and APS share it, so the APS's fill factor
  // (0.22 of an 18.5 µm pixel) and its 555 nm quantum efficiency; 14.8 fA per sensor-plane lux.
  double photodiode_area_um2 = 0.22 * 18.5 * 18.5;
  double quantum_efficiency = 0.3;
  double reference_photocurrent_fa = 1000.0 * photocurrentPerLuxFa(0.22 * 18.5 * 18.5, 0.3);  // the cutoff saturates here
  double dark_current_fa = 0.05 * photocurrentPerLuxFa(0.22 * 18.5 * 18.5, 0.3);              // linear response below, log above
  double leak_rate_hz = 0.01, leak_rate_sigma = 0.5;                                          // log-normal per pixel, mean leak_rate_hz
  double shot_noise_rate_hz = 0.001;  // per pixel in the dark; falls as I_ref / (I + I_ref)
  double hot_pixel_fraction = 0.0, hot_pixel_rate_hz = 200.0;
  double dead_pixel_fraction = 0.0;
  double latency_s = 0.0, jitter_s = 0.0;
  double max_step_fraction = 0.2;  // of the smaller threshold, per sub-step (second order)
  std::uint64_t seed = 1;
  int threads = 0;  // 0: all cores
  void check() const;

  // The photocurrent one sensor-plane lux makes, and the stated currents as the illuminances that
  // make them: the emulator runs on sensor-plane lux, the photocurrent's measure.
  double photocurrentPerLux_fa() const { return photocurrentPerLuxFa(photodiode_area_um2, quantum_efficiency); }
  double darkIlluminanceLux() const { return dark_current_fa / photocurrentPerLux_fa(); }
  double referenceIlluminanceLux() const { return reference_photocurrent_fa / photocurrentPerLux_fa(); }

  // The sensor size (the camera's), the seed (the scenario's) and the threads (the run's) are not
  // keys of their own.
  template <class Archive>
  void visit(Archive& a) {
    a("threshold_on", threshold_on, "ON contrast threshold, natural-log units (v2e's default)");
    a("threshold_off", threshold_off, "OFF contrast threshold, natural-log units");
    a("threshold_sigma", threshold_sigma, "per-pixel threshold mismatch σ, drawn once");
    a("reset_noise_sigma", reset_noise_sigma, "σ added to the reference at each event");
    a("refractory_s", refractory_s, "a pixel cannot fire again for this long after an event");
    a("lowpass", lowpass, "the photoreceptor's illuminance-dependent low-pass");
    a("lowpass_order", lowpass_order, "1, or 2: two equal first-order stages in cascade");
    a("cutoff_hz", cutoff_hz, "the low-pass cutoff at and above `reference_photocurrent_fa`, falling with the photocurrent below");
    a("min_cutoff_hz", min_cutoff_hz, "the cutoff never falls below this (the photoreceptor never freezes)");
    a("photodiode_area_um2", photodiode_area_um2, "the photodiode's light-collecting area (the DVS shares the APS's)");
    a("quantum_efficiency", quantum_efficiency, "electrons per photon, at 555 nm (the photometric conversion, photodiode.h)");
    a("reference_photocurrent_fa", reference_photocurrent_fa, "photocurrent at which the cutoff (and the shot-noise fall) saturates");
    a("dark_current_fa", dark_current_fa, "the photodiode's dark current: the response is linear below, log above");
    a.formerly("reference_illuminance_lux", reference_photocurrent_fa, photocurrentPerLux_fa(), "reference_photocurrent_fa");
    a.formerly("dark_illuminance_lux", dark_current_fa, photocurrentPerLux_fa(), "dark_current_fa");
    a("leak_rate_hz", leak_rate_hz, "mean leak (ON) event rate per pixel");
    a("leak_rate_sigma", leak_rate_sigma, "log-normal spread of the per-pixel leak rate");
    a("shot_noise_rate_hz", shot_noise_rate_hz,
      "shot-noise events per pixel in the dark, falling as I_ref / (I + I_ref) with the photocurrent I");
    a("hot_pixel_fraction", hot_pixel_fraction, "share of pixels that fire on their own");
    a("hot_pixel_rate_hz", hot_pixel_rate_hz, "their rate");
    a("dead_pixel_fraction", dead_pixel_fraction, "share of pixels that never fire");
    a("latency_s", latency_s, "added to every event's time");
    a("jitter_s", jitter_s, "σ of a normal jitter on every event's time");
    a("max_step_fraction", max_step_fraction,
      "`lowpass_order: 2` sub-steps, as a fraction of the smaller threshold (first order is solved exactly)");
  }
};

// The photoreceptor's log response (lin-log), continuous with its first derivative.
double photoreceptorLog(double illuminance_lux, double dark_illuminance_lux);
double lowpassCutoffHz(double illuminance_lux, const DvsOptions& o);
double shotNoiseRateHz(double illuminance_lux, const DvsOptions& o);

// Timing jitter is a normal clipped at this many σ, so that an event's time is final once the
// frames have passed it by that much (takeEvents).
inline constexpr double kJitterSigmas = 5.0;

class DvsEmulator {
 public:
  explicit DvsEmulator(const DvsOptions& options);

  // Feeds the next frame of sensor-plane illuminance (width × height, lux) at t_ns; the first frame
  // only initialises the pixels. Times must increase.
  void addFrame(const std::vector<float>& illuminance_lux, std::int64_t t_ns);
  // The events since the last call, sorted by time (then row, column). With jitter, those a later
  // frame's jittered events could still precede stay for a later call (up to 2 · kJitterSigmas ·
  // jitter_s of the latest); flushEvents() hands them over at the end of the stream.
  EventStream takeEvents();
  EventStream flushEvents();
  // Every pixel's state, for resuming: read back into an emulator made with the same options, the
  // next frames give exactly the events an uninterrupted emulator would (the events takeEvents
  // held back are part of it).
  void writeState(std::ostream& out) const;
  void readState(std::istream& in, const std::string& what);

  const DvsOptions& options() const { return options_; }
  double thresholdOn(int x, int y) const { return threshold_on_[index(x, y)]; }
  double thresholdOff(int x, int y) const { return threshold_off_[index(x, y)]; }
  double filteredLog(int x, int y) const { return y_[index(x, y)]; }

 private:
  // What only the exact per-pixel path reads (the fast path's state is in the arrays below).
  struct alignas(64) PixelState {  // one cache line: the exact path's first touch is a miss
    double y1 = 0.0;               // first stage of a second-order low-pass (= y for first order)
    bool hot = false, dead = false;
    // Hot-pixel events are scheduled ahead, so a quiet pixel costs no random draw per frame and the
    // noise does not depend on frame timing.
    std::int64_t next_hot_ns = 0;
    std::uint64_t hot_draws = 0;
  };
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(options_.width) + static_cast<std::size_t>(x);
  }
  void initialiseFromFirstFrame(const std::vector<float>& lux, std::int64_t t_ns);
  // The fast path's view of a row: pointers into the state arrays at the row's first pixel.
  QuietRun quietRunOfRow(int row, const std::vector<float>& lux);
  // One row of a frame: the fast path over its quiet pixels, the exact one over the rest, and the
  // scheduled noise; its events into row_events_[row].
  void simulateRow(int row, const QuietFrame& frame, const std::vector<float>& lux, std::int64_t t_ns);
  void simulatePixel(std::size_t i, double x0, double x1, double e0, double e1, std::int64_t t0_ns, std::int64_t t1_ns,
                     std::vector<Event>& out);
  // Pixel i's frame interval as its stages see it: the input's log (x) and linear (e) ends and the
  // times, and the change detector's state (photoreceptor y, reference, refractory) they advance.
  struct PixelSpan {
    std::size_t i = 0;
    double x0 = 0.0, x1 = 0.0, e0 = 0.0, e1 = 0.0;
    std::int64_t t0_ns = 0, t1_ns = 0;
    double span_ns = 0.0, y = 0.0, ref = 0.0;
    bool reset_pending = false;
    std::int64_t ready_ns = 0;
  };
  // One sub-step of the second-order path: its ends (times in ns), the photoreceptor output at them
  // and the leak's drift of the reference over it.
  struct SecondOrderStep {
    double ta = 0.0, tb = 0.0, ya = 0.0, yb = 0.0, drift = 0.0;
  };
  // A first-order (or no) low-pass: exact crossings piece by piece.
  void advanceFirstOrderPixel(PixelSpan& s, RandomSequence& rng, std::vector<Event>& out) const;
  // Two low-pass stages in cascade: sub-steps, each solved exactly for the photoreceptor, the
  // crossings interpolated linearly inside it.
  void advanceSecondOrderPixel(PixelSpan& s, RandomSequence& rng, std::vector<Event>& out);
  int secondOrderSteps(const PixelSpan& s) const;
  // The second stage's output at the step's end (the first stage's kept in p.y1).
  double secondOrderPhotoreceptor(PixelState& p, double xa, double xb, double ya, double h, bool single_step, double& fast_decay) const;
  // The change detector over one sub-step: its events, the refractory state; returns the reference
  // at the step's end before the leak's drift over it is taken off.
  double secondOrderCrossings(PixelSpan& s, const SecondOrderStep& step, RandomSequence& rng, std::vector<Event>& out) const;
  // The row's shot-noise events in (t0, t1] (e0: the row's illuminance at t0), and its next one
  // scheduled. Shot noise moves neither the photoreceptor nor the reference: it is one Poisson
  // process per row at the row's summed dark rate, each event at a uniformly drawn pixel and thinned
  // to that pixel's illuminance, the same in distribution as one process per pixel, and a quiet
  // pixel's schedule is not read every frame (at a DAVIS346's 10 Hz per pixel that was an eighth of
  // the fast path's bytes).
  // A row's shot-noise process: every pixel's dark rate summed (thinned per event to its light).
  double rowShotRateHz() const;
  void emitRowShotNoise(int row, const float* e0, const float* e1, std::int64_t t0_ns, std::int64_t t1_ns, std::vector<Event>& out);
  // Pixel i's scheduled hot-pixel events in (t0, t1], and the next one scheduled. They move neither
  // the photoreceptor nor the reference, so a quiet pixel with one due needs only this.
  void emitHotPixelEvents(std::size_t i, std::int64_t t0_ns, std::int64_t t1_ns, std::vector<Event>& out);
  // unit_jitter: a standard normal for the timing jitter (drawn from rng when not given).
  void emit(std::size_t i, double t_ns, int polarity, EventLabel label, RandomSequence& rng, std::vector<Event>& out,
            double unit_jitter = NAN) const;
  // Pixel i's next scheduled noise event, or -inf where it needs the exact path whatever its input
  // (dead, second-order low-pass).
  double dueNs(std::size_t i) const;
  // Marks the fast path's per-block bounds unknown (a new or restored state).
  void forgetFastPathBounds();
  std::size_t blockOf(std::size_t i) const;
  // Flags every block with a pixel whose reset is pending (a new or restored state).
  void flagBlocksWithResetsPending();

  DvsOptions options_;
  double log_reference_ = 0.0, fast_tau_s_ = 0.0;  // log E_ref; τ at the maximum cutoff
  double log_slowest_ = 0.0;                       // the input log at and below which the cutoff is at its minimum
  double log_dark_ = 0.0;
  // The reference illuminance: where the cutoff saturates and shot noise has fallen to half its dark rate.
  double reference_lux_ = 0.0;
  // Per-pixel state as separate arrays, so the quiet-pixel fast path (dvs_quiet_pixels.h) runs
  // through them in vectors. The leak drifts the reference continuously; ref_ holds its value at
  // ref_time_ns_ and is brought forward when it is needed. x_ is the input log at the last frame (its
  // lin-log response), kept so that a static pixel costs no log.
  // The photoreceptor output is single precision (dvs_quiet_pixels.h says why), the reference double.
  std::vector<float> x_, y_;
  // ready_ns_: while a reset is pending (refractory), when the reference is re-memorised; -inf else.
  std::vector<double> ref_, ref_time_ns_, ready_ns_, due_ns_;
  // The fast path's own: until when a pixel at rest cannot fire on an unchanged input, and per block
  // of pixels whether those bounds are up to date, their least, and a bound on its earliest noise.
  std::vector<double> settled_until_ns_, block_settled_until_ns_, block_due_ns_;
  std::vector<std::uint8_t> block_bounds_known_, block_always_exact_;
  // Per block: whether a pixel of it may have a reset pending (set where the exact path leaves one;
  // the fast path clears it when it finds none), so that a block with none costs no read of
  // ready_ns_. Derived from ready_ns_, so not part of the saved state.
  std::vector<std::uint8_t> block_resets_maybe_pending_;
  std::vector<float> threshold_on_, threshold_off_, leak_per_ns_;
  std::vector<PixelState> pixels_;
  // Per row: the next shot-noise event of the row's process, and how many draws it has made.
  std::vector<std::int64_t> row_next_shot_ns_;
  std::vector<std::uint64_t> row_shot_draws_;
  std::vector<float> last_frame_;
  std::int64_t last_t_ns_ = 0;
  std::uint64_t interval_ = 0;
  bool initialised_ = false;
  EventStream pending_;
  std::vector<std::vector<Event>> row_events_;  // per row, reused between frames
  // Per frame, reused: per row the pixels the fast path lists for the exact path and for their noise,
  // with their values at the frame's start.
  std::vector<int> flagged_, noisy_;
  std::vector<float> flagged_e0_, flagged_x0_;
  EventSorter sorter_;                      // the frame's events, its scratch kept between frames
  std::shared_ptr<tbb::task_arena> arena_;  // when options_.threads > 0; made on first use (copies share it)
};

}  // namespace leo::eventcam
