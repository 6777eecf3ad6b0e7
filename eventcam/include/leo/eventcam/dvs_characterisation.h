#pragma once
// The DVS emulator measured as a lab measures a camera: still, uniform light for its background
// activity; a step of light for its latency, jitter and the probability of an event (the S-curve);
// a small flicker for its photoreceptor's bandwidth. Each measurement drives a DvsEmulator with
// synthetic sensor-plane illuminance and looks only at what it emits (the bandwidth reads the
// photoreceptor's output, as a lab reads the pixel's test output), and each has the model the
// emulator states beside it (docs/sensor-characterisation.md), so the two can be compared.
#include <cstdint>
#include <vector>

#include "leo/eventcam/dvs.h"

namespace leo::eventcam {

// Background activity under still, uniform light: events per pixel per second, by cause.
struct BackgroundActivity {
  double illuminance_lux = 0.0, pixel_seconds = 0.0;
  std::uint64_t events = 0, on_events = 0, shot_events = 0, leak_events = 0, hot_events = 0, other_events = 0;
  double rateHz() const { return pixel_seconds > 0.0 ? static_cast<double>(events) / pixel_seconds : 0.0; }
  // Per group of pixels (row-major, equal sizes), the shot-noise events: for a chi-square.
  std::vector<std::uint64_t> shot_events_per_group;
  int pixels_per_group = 0;
};

struct StillLight {
  int width = 64, height = 64;
  double duration_s = 10.0;
  double frame_interval_s = 0.01;  // still frames; the emulator's noise does not depend on their timing
  int groups = 64;
};
BackgroundActivity measureBackgroundActivity(const DvsOptions& sensor, double illuminance_lux, const StillLight& light);
// What the emulator states: shot noise at this light, the mean leak rate (each leak period
// lengthened by the refractory period) and the hot pixels' share.
double modelBackgroundRateHz(const DvsOptions& sensor, double illuminance_lux);
double modelLeakRateHz(const DvsOptions& sensor);

// A step from illuminance_lux to illuminance_lux × (1 + contrast) at every pixel after the
// photoreceptor settled: each pixel's first ON event after the step.
struct StepResponse {
  double illuminance_lux = 0.0, contrast = 0.0;
  int pixels = 0, fired = 0;             // pixels, and those with an ON event within the window
  std::vector<double> latencies_s;       // of the pixels that fired, in pixel order
  double median_s = 0.0, sigma_s = 0.0;  // of latencies_s (σ: the sample standard deviation)
  double probability() const { return pixels > 0 ? static_cast<double>(fired) / pixels : 0.0; }
};

struct LightStep {
  int width = 32, height = 32;
  double settle_s = 3.0;   // ≥ a few time constants at the slowest cutoff
  double window_s = 0.05;  // after the step: an ON event later than this is not the step's
  double ramp_s = 1e-6;    // the step's rise (the emulator interpolates between frames)
  double frame_interval_s = 0.001;
};
StepResponse measureStep(const DvsOptions& sensor, double illuminance_lux, double contrast, const LightStep& step);
// The emulator's first-order photoreceptor after the step: its output climbs d to the threshold
// after -τ ln(1 - d / ln(1 + c)), τ = 1 / (2π f_c) at the stepped light, plus the fixed latency;
// d = θ_on without a leak, and θ_on / 2 for the median pixel with one (a pixel at rest sits anywhere
// in its leak cycle, its reference uniformly up to θ below the threshold). Infinite where the step
// falls short. The jitter is not in it.
double modelStepLatencyS(const DvsOptions& sensor, double illuminance_lux, double contrast);
// The S-curve: without a leak P(ln(1 + c) ≥ θ), θ ~ N(θ_on, σ); with one, E[min(1, ln(1 + c) / θ)]
// over θ (the share of the leak cycle from which the step fires).
double modelEventProbability(const DvsOptions& sensor, double contrast);

// The photoreceptor's -3 dB frequency at this light, from its output's response to a 1 % flicker.
double measurePhotoreceptorBandwidthHz(const DvsOptions& sensor, double illuminance_lux);

}  // namespace leo::eventcam
