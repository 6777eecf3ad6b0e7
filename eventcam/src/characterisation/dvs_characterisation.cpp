#include "leo/eventcam/dvs_characterisation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "leo/core/error.h"
#include "leo/core/order_statistics.h"
#include "leo/core/time.h"

namespace leo::eventcam {
namespace {

DvsOptions sized(DvsOptions o, int width, int height) {
  o.width = width, o.height = height;
  return o;
}

std::vector<float> uniform(const DvsOptions& o, double lux) {
  return std::vector<float>(static_cast<std::size_t>(o.width) * static_cast<std::size_t>(o.height), static_cast<float>(lux));
}

double sampleSigma(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double ss = 0.0;
  for (const double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

}  // namespace

BackgroundActivity measureBackgroundActivity(const DvsOptions& sensor, double illuminance_lux, const StillLight& light) {
  if (light.groups < 1 || (light.width * light.height) % light.groups != 0)
    throw std::invalid_argument("measureBackgroundActivity: the pixels must split into equal groups");
  const DvsOptions o = sized(sensor, light.width, light.height);
  DvsEmulator dvs(o);
  const std::vector<float> frame = uniform(o, illuminance_lux);
  const auto frames = static_cast<std::int64_t>(std::llround(light.duration_s / light.frame_interval_s));
  BackgroundActivity a;
  a.illuminance_lux = illuminance_lux;
  a.pixels_per_group = light.width * light.height / light.groups;
  a.shot_events_per_group.assign(static_cast<std::size_t>(light.groups), 0);
  for (std::int64_t k = 0; k <= frames + 1; ++k) {
    if (k <= frames) dvs.addFrame(frame, secondsToNs(static_cast<double>(k) * light.frame_interval_s));
    for (const Event& e : k <= frames ? dvs.takeEvents() : dvs.flushEvents()) {
      ++a.events;
      a.on_events += e.polarity > 0;
      switch (e.label) {
        case EventLabel::kShot:
          ++a.shot_events;
          ++a.shot_events_per_group[static_cast<std::size_t>((e.y * light.width + e.x) / a.pixels_per_group)];
          break;
        case EventLabel::kLeak: ++a.leak_events; break;
        case EventLabel::kHot: ++a.hot_events; break;
        default: ++a.other_events; break;
      }
    }
  }
  a.pixel_seconds = static_cast<double>(light.width * light.height) * static_cast<double>(frames) * light.frame_interval_s;
  return a;
}

double modelLeakRateHz(const DvsOptions& o) {
  // A leak event resets the reference after the refractory period, and the drift starts again then.
  return o.leak_rate_hz > 0.0 ? 1.0 / (1.0 / o.leak_rate_hz + o.refractory_s) : 0.0;
}

double modelBackgroundRateHz(const DvsOptions& o, double illuminance_lux) {
  const double alive = 1.0 - o.dead_pixel_fraction;
  return alive * (shotNoiseRateHz(illuminance_lux, o) + modelLeakRateHz(o) + o.hot_pixel_fraction * o.hot_pixel_rate_hz);
}

StepResponse measureStep(const DvsOptions& sensor, double illuminance_lux, double contrast, const LightStep& step) {
  const DvsOptions o = sized(sensor, step.width, step.height);
  DvsEmulator dvs(o);
  const std::vector<float> before = uniform(o, illuminance_lux), after = uniform(o, illuminance_lux * (1.0 + contrast));
  const std::int64_t step_ns = secondsToNs(step.settle_s);
  const double settle_dt_s = std::max(step.frame_interval_s, step.settle_s / 1000.0);
  const auto settle_frames = static_cast<int>(std::ceil(step.settle_s / settle_dt_s));
  for (int k = 0; k < settle_frames; ++k) dvs.addFrame(before, secondsToNs(k * settle_dt_s));
  dvs.addFrame(before, step_ns);
  dvs.takeEvents();
  const std::int64_t risen_ns = step_ns + std::max<std::int64_t>(1, secondsToNs(step.ramp_s));
  dvs.addFrame(after, risen_ns);
  std::vector<double> first_on_s(static_cast<std::size_t>(o.width * o.height), std::numeric_limits<double>::infinity());
  auto collect = [&](const EventStream& events) {
    for (const Event& e : events) {
      double& first = first_on_s[static_cast<std::size_t>(e.y * o.width + e.x)];
      if (e.polarity > 0 && e.label == EventLabel::kSignal) first = std::min(first, nsToSeconds(e.t_ns - step_ns));
    }
  };
  collect(dvs.takeEvents());
  for (double t = step.frame_interval_s; t <= step.window_s + 1e-12; t += step.frame_interval_s) {
    dvs.addFrame(after, risen_ns + secondsToNs(t));
    collect(dvs.takeEvents());
  }
  collect(dvs.flushEvents());
  StepResponse r;
  r.illuminance_lux = illuminance_lux, r.contrast = contrast, r.pixels = o.width * o.height;
  for (const double t : first_on_s)
    if (t <= step.window_s) r.latencies_s.push_back(t);
  r.fired = static_cast<int>(r.latencies_s.size());
  std::vector<double> latencies = r.latencies_s;
  r.median_s = interpolatedQuantile(latencies, 0.5);
  r.sigma_s = sampleSigma(r.latencies_s);
  return r;
}

double modelStepLatencyS(const DvsOptions& o, double illuminance_lux, double contrast) {
  const double log_step = photoreceptorLog(illuminance_lux * (1.0 + contrast), o.darkIlluminanceLux()) -
                          photoreceptorLog(illuminance_lux, o.darkIlluminanceLux());
  // With a leak, a pixel at rest sits anywhere in its leak cycle: its reference is (1 - u) θ below
  // the ON threshold, u uniform, and the median pixel half a threshold from firing.
  const double to_threshold = o.leak_rate_hz > 0.0 ? 0.5 * o.threshold_on : o.threshold_on;
  if (log_step < to_threshold) return std::numeric_limits<double>::infinity();
  const double tau_s = o.lowpass ? 1.0 / (2.0 * M_PI * lowpassCutoffHz(illuminance_lux * (1.0 + contrast), o)) : 0.0;
  return -tau_s * std::log(1.0 - to_threshold / log_step) + o.latency_s;
}

double modelEventProbability(const DvsOptions& o, double contrast) {
  const double log_step = std::log1p(contrast);
  // P(fire | θ): without a leak, whether the step reaches θ; with one, the share of the leak cycle
  // from which it does, min(1, step / θ). Then over θ ~ N(θ_on, σ), clamped as the emulator draws it.
  auto given = [&](double theta) { return o.leak_rate_hz > 0.0 ? std::min(1.0, log_step / theta) : (log_step >= theta ? 1.0 : 0.0); };
  if (o.threshold_sigma <= 0.0) return given(o.threshold_on);
  if (o.leak_rate_hz <= 0.0) return 0.5 * std::erfc(-(log_step - o.threshold_on) / (o.threshold_sigma * std::sqrt(2.0)));
  constexpr int kNodes = 801;  // ±8 σ
  double p = 0.0, weight = 0.0;
  for (int k = 0; k < kNodes; ++k) {
    const double z = -8.0 + 16.0 * k / (kNodes - 1), w = std::exp(-0.5 * z * z);
    p += w * given(std::max(0.01, o.threshold_on + o.threshold_sigma * z)), weight += w;
  }
  return p / weight;
}

double measurePhotoreceptorBandwidthHz(const DvsOptions& sensor, double illuminance_lux) {
  // The output's rise to a 1 % step, sampled at geometric times from 1 µs to 100 s: the time it
  // takes to 1 - 1/e of its rise is τ, and the -3 dB frequency of a first-order stage 1 / (2π τ).
  DvsOptions o = sized(sensor, 1, 1);
  o.leak_rate_hz = o.shot_noise_rate_hz = o.hot_pixel_fraction = o.dead_pixel_fraction = 0.0;
  if (!o.lowpass) return std::numeric_limits<double>::infinity();
  DvsEmulator dvs(o);
  const double stepped_lux = illuminance_lux * 1.01;
  dvs.addFrame({static_cast<float>(illuminance_lux)}, 0);
  const double y0 = dvs.filteredLog(0, 0);
  dvs.addFrame({static_cast<float>(stepped_lux)}, 1);
  const double y_end = photoreceptorLog(stepped_lux, o.darkIlluminanceLux());
  const double target = y0 + (1.0 - std::exp(-1.0)) * (y_end - y0);
  double t_prev_s = nsToSeconds(1), y_prev = dvs.filteredLog(0, 0);  // the step rose by then
  for (double t_s = 1e-6; t_s <= 100.0; t_s *= 1.01) {
    dvs.addFrame({static_cast<float>(stepped_lux)}, secondsToNs(t_s));
    const double y = dvs.filteredLog(0, 0);
    if (y >= target) {
      const double f = (target - y_prev) / (y - y_prev);
      const double tau_s = std::exp(std::log(t_prev_s) + f * (std::log(t_s) - std::log(t_prev_s)));
      return 1.0 / (2.0 * M_PI * tau_s);
    }
    t_prev_s = t_s, y_prev = y;
  }
  return 0.0;
}

}  // namespace leo::eventcam
