#pragma once
// When `leosim run` renders. Fixed: at a constant rate. Adaptive (ESIM's rule): the next render
// comes after dt = max_log_change / r, r the predicted rate of log-illuminance change (a high
// quantile over pixels of |Δ log E| / Δt between the last two frames), clamped to
// [1 / max_rate_hz, 1 / min_rate_hz]. Either way, forced times (APS exposure sub-frames, resume
// checkpoints, the end) are always rendered, and each render records why it was made.
// On the bench the adaptive rule sits at its cap: the mock-up's outline against the black room is
// a log step of ~8 across a pixel, and any motion makes that quantile large. The events do not
// need it (a pixel whose brightness changes one way between frames gets the same events from the
// DVS's linear log interpolation at any spacing): measured with `leosim study convergence
// --own-time-sampling`, 40 fixed frames/s give the events of 400 (docs/render-quality.md, "Fewer frames").
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace leo::sim {

struct TimeSamplingOptions {
  bool adaptive = false;
  double rate_hz = 200.0;     // fixed mode
  double min_rate_hz = 50.0;  // adaptive mode bounds
  double max_rate_hz = 1000.0;
  double max_log_change = 0.1;  // per rendered frame, natural-log units (half a DVS threshold)
  double quantile = 0.999;      // of per-pixel change rates: a few glint pixels do not set the pace
  void check() const;

  template <class Archive>
  void visit(Archive& a) {
    a.choice(
        "time_sampling", adaptive, {{"fixed", false}, {"adaptive", true}},
        "`fixed`: every 1/`render_rate_hz`; `adaptive`: ESIM's rule, the next frame when the predicted log change (from the motion AOV "
        "and the last two frames) reaches `max_log_change`");
    a("render_rate_hz", rate_hz, "fixed mode: frames per simulated second");
    a("min_rate_hz", min_rate_hz, "adaptive mode: the least rate");
    a("max_rate_hz", max_rate_hz, "adaptive mode: the greatest rate");
    a("max_log_change", max_log_change, "adaptive mode: predicted log change per frame, natural-log units");
    a("change_quantile", quantile, "of per-pixel change rates, so that a few glint pixels do not set the pace");
  }
};

// The quantile of |log E1 − log E0| / dt over pixels, with the photoreceptor's lin-log response
// (so pixels darker than dark_lux do not turn noise into huge log changes).
double logChangeRatePerS(const std::vector<float>& lux0, const std::vector<float>& lux1, double dt_s, double dark_lux, double quantile);

// The same quantile predicted from one frame and its motion AOV: |∇ log E · v| per pixel, with
// central differences (ESIM's rule, which sees a moving edge before it has moved).
double motionLogChangeRatePerS(const std::vector<float>& lux, const std::vector<float>& motion_px_s, int width, int height, double dark_lux,
                               double quantile);

// The adaptive pace after a frame, as leosim run and the convergence study both pace: the larger of
// the motion AOV's prediction (from_motion_per_s, motionLogChangeRatePerS) and what the change since
// the last frame, dt_s before, shows (lighting changes, glints the motion cannot predict); without a
// last frame (nullptr), the prediction alone.
double pacingLogRatePerS(double from_motion_per_s, const std::vector<float>* last_lux, const std::vector<float>& lux, double dt_s,
                         double dark_lux, double quantile);

enum class RenderReason { kStart, kRate, kAdaptive, kMinRate, kMaxRate, kForced };
const char* renderReasonName(RenderReason r);

class RenderSchedule {
 public:
  // forced_ns: times that must be rendered (any order, duplicates allowed), within [start, end].
  RenderSchedule(const TimeSamplingOptions& options, std::int64_t start_ns, std::int64_t end_ns, std::vector<std::int64_t> forced_ns);
  // The render after t_ns (given the predicted log-change rate, used in adaptive mode); returns
  // false after the end.
  bool next(std::int64_t t_ns, double log_rate_per_s, std::int64_t& next_ns, RenderReason& why) const;
  std::int64_t startNs() const { return start_ns_; }
  std::int64_t endNs() const { return end_ns_; }

 private:
  TimeSamplingOptions o_;
  std::int64_t start_ns_, end_ns_;
  std::vector<std::int64_t> forced_;  // sorted, unique
};

// Counts of frames by reason, for summary.json.
using RenderReasonCounts = std::map<std::string, long>;

}  // namespace leo::sim
