#pragma once
// The DAVIS 346 APS (frame) readout: global shutter, an exposure that integrates sensor-plane
// illuminance over [t_start, t_start + exposure_s] from several rendered sub-frames (so fast motion
// blurs), photon shot noise, dark current, PRNU/DSNU, full well, conversion gain, read noise and a
// 10-bit ADC. Colour is modelled per pixel as three filtered channels (the DAVIS 346 colour's
// demosaiced output); a pixel is saturated when any of its channels clips.
//
// Photometric approximation: the renderer's channels are photometric (Y in cd/m², so R = G = B = 1
// is a white of 1 cd/m²), and a lux at the sensor is converted to photons as if all light were at
// 555 nm: 1 lx = 1/683 W/m², i.e. 4.09e15 photons/(s·m²). Per-channel quantum efficiencies absorb the
// spectral mismatch; good enough for "where does the frame saturate", not for colour science.
#include <cmath>
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <memory>
#include <vector>

#include "leo/core/time.h"

namespace leo::eventcam {

struct ApsOptions {
  int width = 346, height = 260;
  bool colour = true;
  double exposure_s = 0.5e-3;
  double frame_rate_hz = 20.0;
  double pixel_pitch_m = 18.5e-6;
  double fill_factor = 0.22;
  // Mono uses quantum_efficiency; colour multiplies it by each filter's transmission.
  double quantum_efficiency = 0.3;
  double filter_r = 0.8, filter_g = 0.9, filter_b = 0.7;
  double full_well_e = 20000.0;
  double conversion_gain_dn_per_e = 0.05;  // a full well lands at 1016 DN with the black level: the well clips first
  double black_level_dn = 16.0;
  double read_noise_e = 32.0;  // full well / read noise ≈ 56 dB, the DAVIS 346's stated APS range
  double dark_current_e_per_s = 50.0;
  double prnu_sigma = 0.01;    // gain mismatch, relative
  double dsnu_e_per_s = 10.0;  // dark-current mismatch, σ
  int adc_bits = 10;
  // Rendered instants inside one exposure beyond its start (motion blur); 0: its start alone, held
  // over the exposure (no blur, for exposures short against the motion: the bench's 0.5 ms).
  int sub_frames_per_exposure = 0;
  std::uint64_t seed = 1;
  void check() const;
  int channels() const { return colour ? 3 : 1; }

  // The sensor size and pixel pitch (the camera's) and the seed (the scenario's) are not keys of
  // their own.
  template <class Archive>
  void visit(Archive& a) {
    a("colour", colour, "RGB frames through the colour filters; false: mono (luminance)");
    a("exposure_s", exposure_s, "exposure time of each frame");
    a("frame_rate_hz", frame_rate_hz, "frames per second");
    a("sub_frames_per_exposure", sub_frames_per_exposure,
      "rendered instants inside one exposure beyond its start (motion blur); 0: its start alone, held over the exposure");
    a("fill_factor", fill_factor, "the photodiode's share of the pixel's area");
    a("quantum_efficiency", quantum_efficiency, "electrons per photon (photometric approximation at 555 nm)");
    a("filter_r", filter_r, "red filter transmission (colour)");
    a("filter_g", filter_g, "green filter transmission (colour)");
    a("filter_b", filter_b, "blue filter transmission (colour)");
    a("full_well_e", full_well_e, "full-well capacity, electrons");
    a("conversion_gain_dn_per_e", conversion_gain_dn_per_e, "ADC counts per electron");
    a("black_level_dn", black_level_dn, "offset added before quantisation");
    a("read_noise_e", read_noise_e, "read noise σ, electrons");
    a("dark_current_e_per_s", dark_current_e_per_s, "mean dark current");
    a("prnu_sigma", prnu_sigma, "per-pixel gain mismatch σ, relative");
    a("dsnu_e_per_s", dsnu_e_per_s, "per-pixel dark-current mismatch σ");
    a("adc_bits", adc_bits, "ADC resolution");
  }
  double framePeriodS() const { return 1.0 / frame_rate_hz; }
};

// Photons per second reaching one pixel's photodiode per lux of sensor-plane illuminance.
double photonsPerLuxSecond(const ApsOptions& o);

struct ApsFrame {
  int width = 0, height = 0, channels = 1;
  std::uint64_t index = 0;  // the frame_index it was read out as
  std::int64_t t_start_ns = 0, t_end_ns = 0;
  std::vector<std::uint16_t> dn;        // width × height × channels, interleaved, 0 .. 2^bits − 1
  std::vector<std::uint8_t> saturated;  // width × height: 1 when any channel clipped (full well or ADC)
  // Percentage of saturated pixels, over the whole frame or over the pixels where mask is non-zero
  // (0 when the mask is empty).
  double saturatedPercent() const;
  double saturatedPercent(const std::vector<std::uint8_t>& mask) const;
};

// Integrates sensor-plane illuminance over an exposure from sub-frames given at increasing times,
// treating the illuminance as linear in time between sub-frames (the same assumption the DVS makes).
// Each sub-frame is width × height × channels lux; mono uses one channel (luminance).
class ExposureIntegrator {
 public:
  ExposureIntegrator(std::int64_t t_start_ns, std::int64_t t_end_ns, std::size_t values);
  // Adds the sub-frame at t_ns. Times must increase; sub-frames outside the exposure only bound it.
  void add(const std::vector<float>& lux, std::int64_t t_ns);
  // True once a sub-frame at or after the exposure's end has arrived.
  bool complete() const { return have_last_ && last_t_ns_ >= t_end_ns_; }
  // The exposure's mean illuminance per value (lux). Requires complete() and a sub-frame at or
  // before the start.
  std::vector<float> meanLux() const;
  std::int64_t startNs() const { return t_start_ns_; }
  std::int64_t endNs() const { return t_end_ns_; }
  void writeState(std::ostream& out) const;
  static ExposureIntegrator readState(std::istream& in, const std::string& what);

 private:
  std::int64_t t_start_ns_, t_end_ns_;
  std::vector<double> lux_seconds_;
  std::vector<float> last_;
  std::int64_t last_t_ns_ = 0;
  bool have_last_ = false, started_ = false;
};

class ApsSensor {
 public:
  explicit ApsSensor(const ApsOptions& options);
  // Reads out an exposure from its mean sensor-plane illuminance (width × height × channels lux).
  // Noise is drawn from (seed, frame_index, pixel), so a frame is the same whatever the thread count
  // or the order frames are read in.
  ApsFrame readOut(const std::vector<float>& mean_lux, std::int64_t t_start_ns, std::uint64_t frame_index) const;
  const ApsOptions& options() const { return options_; }

 private:
  ApsOptions options_;
  std::vector<float> gain_;          // per pixel, 1 + PRNU
  std::vector<float> dark_e_per_s_;  // per pixel, dark current + DSNU
};

}  // namespace leo::eventcam

namespace leo::eventcam {

// Global-shutter frames at a fixed rate from a time-ordered stream of sub-frames: exposure k covers
// [first_ns + k / frame_rate_hz, + exposure_s]. Every sub-frame is offered; an exposure is read out
// as soon as a sub-frame at or after its end arrives.
class ApsRecorder {
 public:
  ApsRecorder(const ApsOptions& options, std::int64_t first_exposure_ns);
  void addSubFrame(const std::vector<float>& lux, std::int64_t t_ns);
  std::vector<ApsFrame> takeFrames();
  // The sub-frame times exposures in [from_ns, to_ns] need: each start and end, and
  // sub_frames_per_exposure - 1 evenly between (so motion blurs), sorted; with 0, each start.
  std::vector<std::int64_t> subFrameTimes(std::int64_t from_ns, std::int64_t to_ns) const;
  std::int64_t exposureStartNs(std::uint64_t k) const;
  std::int64_t exposureEndNs(std::uint64_t k) const { return exposureStartNs(k) + secondsToNs(sensor_.options().exposure_s); }
  // The sub-frame time after which exposure k is read out: its end, or its start where that is held.
  std::int64_t readOutNs(std::uint64_t k) const {
    return sensor_.options().sub_frames_per_exposure == 0 ? exposureStartNs(k) : exposureEndNs(k);
  }
  std::uint64_t nextFrameIndex() const { return next_; }
  const ApsOptions& options() const { return sensor_.options(); }
  // For resuming (every finished frame taken; an open exposure is saved with its partial sums).
  void writeState(std::ostream& out) const;
  void readState(std::istream& in, const std::string& what);

 private:
  void addHeldInstant(const std::vector<float>& lux, std::int64_t t_ns);
  void addToExposures(const std::vector<float>& lux, std::int64_t t_ns);
  ApsSensor sensor_;
  std::int64_t first_ns_;
  std::uint64_t next_ = 0;  // the exposure being (or next to be) integrated
  std::unique_ptr<ExposureIntegrator> open_;
  std::vector<float> last_;
  std::int64_t last_t_ns_ = 0;
  bool have_last_ = false;
  std::vector<ApsFrame> done_;
};

}  // namespace leo::eventcam
