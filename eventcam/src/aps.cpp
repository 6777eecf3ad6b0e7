#include "leo/eventcam/aps.h"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "leo/core/binary_state.h"
#include "leo/core/error.h"
#include "leo/eventcam/photodiode.h"
#include "leo/core/rng.h"
#include "leo/core/time.h"

namespace leo::eventcam {
namespace {

std::string num(double v) { return fmt::format("{}", v); }

}  // namespace

void ApsOptions::check() const {
  if (width <= 0 || height <= 0) throw OptionError("width", "a sensor size > 0", fmt::format("{} x {}", width, height));
  if (!(exposure_s > 0.0)) throw OptionError("exposure_s", "a number > 0", num(exposure_s));
  if (!(frame_rate_hz > 0.0)) throw OptionError("frame_rate_hz", "a number > 0", num(frame_rate_hz));
  if (exposure_s > 1.0 / frame_rate_hz)
    throw OptionError("exposure_s", fmt::format("at most the frame period 1/frame_rate_hz = {} s", 1.0 / frame_rate_hz), num(exposure_s));
  if (!(pixel_pitch_m > 0.0)) throw OptionError("pixel_pitch_m", "a number > 0", num(pixel_pitch_m));
  if (!(fill_factor > 0.0 && fill_factor <= 1.0)) throw OptionError("fill_factor", "a number in (0, 1]", num(fill_factor));
  if (!(quantum_efficiency > 0.0 && quantum_efficiency <= 1.0))
    throw OptionError("quantum_efficiency", "a number in (0, 1]", num(quantum_efficiency));
  for (auto [name, v] : {std::pair{"filter_r", filter_r}, {"filter_g", filter_g}, {"filter_b", filter_b}})
    if (!(v > 0.0 && v <= 1.0)) throw OptionError(name, "a number in (0, 1]", num(v));
  if (!(full_well_e > 0.0)) throw OptionError("full_well_e", "a number > 0", num(full_well_e));
  if (!(conversion_gain_dn_per_e > 0.0)) throw OptionError("conversion_gain_dn_per_e", "a number > 0", num(conversion_gain_dn_per_e));
  if (adc_bits < 1 || adc_bits > 16) throw OptionError("adc_bits", "an integer in 1..16", std::to_string(adc_bits));
  if (!(black_level_dn >= 0.0 && black_level_dn < std::ldexp(1.0, adc_bits) - 1.0))
    throw OptionError("black_level_dn", "a number in [0, 2^adc_bits - 1)", num(black_level_dn));
  if (!(read_noise_e >= 0.0)) throw OptionError("read_noise_e", "a number >= 0", num(read_noise_e));
  if (!(dark_current_e_per_s >= 0.0)) throw OptionError("dark_current_e_per_s", "a number >= 0", num(dark_current_e_per_s));
  if (!(prnu_sigma >= 0.0 && prnu_sigma < 0.5)) throw OptionError("prnu_sigma", "a number in [0, 0.5)", num(prnu_sigma));
  if (sub_frames_per_exposure < 0 || sub_frames_per_exposure > 1000)
    throw OptionError("sub_frames_per_exposure", "an integer in 0..1000 (0: the exposure's start, held)",
                      std::to_string(sub_frames_per_exposure));
  if (!(dsnu_e_per_s >= 0.0)) throw OptionError("dsnu_e_per_s", "a number >= 0", num(dsnu_e_per_s));
}

double photonsPerLuxSecond(const ApsOptions& o) { return kPhotonsPerLumenSecond * o.pixel_pitch_m * o.pixel_pitch_m * o.fill_factor; }

double ApsFrame::saturatedPercent() const {
  if (saturated.empty()) return 0.0;
  const auto n = std::count(saturated.begin(), saturated.end(), std::uint8_t{1});
  return 100.0 * static_cast<double>(n) / static_cast<double>(saturated.size());
}

double ApsFrame::saturatedPercent(const std::vector<std::uint8_t>& mask) const {
  if (mask.size() != saturated.size()) throw InputError(fmt::format("mask has {} pixels, the APS frame {}", mask.size(), saturated.size()));
  std::size_t in = 0, sat = 0;
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) {
      ++in;
      sat += saturated[i];
    }
  return in ? 100.0 * static_cast<double>(sat) / static_cast<double>(in) : 0.0;
}

ExposureIntegrator::ExposureIntegrator(std::int64_t t_start_ns, std::int64_t t_end_ns, std::size_t values)
    : t_start_ns_(t_start_ns), t_end_ns_(t_end_ns), lux_seconds_(values, 0.0) {
  if (t_end_ns <= t_start_ns) throw InputError(fmt::format("exposure [{}, {}] ns is empty", t_start_ns, t_end_ns));
}

void ExposureIntegrator::add(const std::vector<float>& lux, std::int64_t t_ns) {
  if (lux.size() != lux_seconds_.size())
    throw InputError(fmt::format("sub-frame has {} values, the exposure {}", lux.size(), lux_seconds_.size()));
  if (have_last_ && t_ns <= last_t_ns_)
    throw InputError(fmt::format("sub-frame time {} ns is not after the previous one's {} ns", t_ns, last_t_ns_));
  if (t_ns <= t_start_ns_) started_ = true;
  if (have_last_) {
    // The overlap of [last, t] with the exposure, integrated exactly for a linear ramp.
    const std::int64_t a = std::max(last_t_ns_, t_start_ns_), b = std::min(t_ns, t_end_ns_);
    if (b > a) {
      const double span = static_cast<double>(t_ns - last_t_ns_);
      const double fa = static_cast<double>(a - last_t_ns_) / span, fb = static_cast<double>(b - last_t_ns_) / span;
      const double w = nsToSeconds(b - a);
      for (std::size_t i = 0; i < lux.size(); ++i) {
        const double v0 = last_[i], v1 = lux[i];
        lux_seconds_[i] += 0.5 * w * ((v0 + fa * (v1 - v0)) + (v0 + fb * (v1 - v0)));
      }
    }
  }
  last_ = lux;
  last_t_ns_ = t_ns;
  have_last_ = true;
}

std::vector<float> ExposureIntegrator::meanLux() const {
  if (!started_) throw InputError(fmt::format("exposure starting at {} ns has no sub-frame at or before its start", t_start_ns_));
  if (!complete()) throw InputError(fmt::format("exposure ending at {} ns has no sub-frame at or after its end", t_end_ns_));
  const double inv = 1.0 / nsToSeconds(t_end_ns_ - t_start_ns_);
  std::vector<float> mean(lux_seconds_.size());
  for (std::size_t i = 0; i < mean.size(); ++i) mean[i] = static_cast<float>(lux_seconds_[i] * inv);
  return mean;
}

ApsSensor::ApsSensor(const ApsOptions& options) : options_(options) {
  options_.check();
  const std::size_t n = static_cast<std::size_t>(options_.width) * static_cast<std::size_t>(options_.height);
  gain_.resize(n);
  dark_e_per_s_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Fixed-pattern noise is drawn once per pixel, so it repeats from frame to frame.
    RandomSequence rng(options_.seed, RngStream::kApsNoise, i, 0, 0);
    gain_[i] = static_cast<float>(std::max(0.0, 1.0 + rng.normal(0.0, options_.prnu_sigma)));
    dark_e_per_s_[i] = static_cast<float>(std::max(0.0, options_.dark_current_e_per_s + rng.normal(0.0, options_.dsnu_e_per_s)));
  }
}

ApsFrame ApsSensor::readOut(const std::vector<float>& mean_lux, std::int64_t t_start_ns, std::uint64_t frame_index) const {
  const ApsOptions& o = options_;
  const int ch = o.channels();
  const std::size_t n = gain_.size();
  if (mean_lux.size() != n * static_cast<std::size_t>(ch))
    throw InputError(fmt::format("APS input has {} values, expected {} x {} x {}", mean_lux.size(), o.width, o.height, ch));
  ApsFrame f;
  f.width = o.width;
  f.height = o.height;
  f.channels = ch;
  f.index = frame_index;
  f.t_start_ns = t_start_ns;
  f.t_end_ns = t_start_ns + secondsToNs(o.exposure_s);
  f.dn.resize(mean_lux.size());
  f.saturated.assign(n, 0);
  const double photons_per_lux = photonsPerLuxSecond(o) * o.exposure_s;
  const double filters[3] = {o.filter_r, o.filter_g, o.filter_b};
  const double adc_max = std::ldexp(1.0, o.adc_bits) - 1.0;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 2048), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      RandomSequence rng(o.seed, RngStream::kApsNoise, i, frame_index + 1, 1);
      bool clipped = false;
      for (int c = 0; c < ch; ++c) {
        const std::size_t k = i * static_cast<std::size_t>(ch) + static_cast<std::size_t>(c);
        const double qe = o.quantum_efficiency * (ch == 3 ? filters[c] : 1.0);
        const double mean_e = std::max(0.0, static_cast<double>(mean_lux[k])) * photons_per_lux * qe * static_cast<double>(gain_[i]) +
                              static_cast<double>(dark_e_per_s_[i]) * o.exposure_s;
        // Photon and dark shot noise (Poisson), the well clips, then the readout adds its noise.
        double e = static_cast<double>(rng.poisson(mean_e));
        bool sat = e >= o.full_well_e;
        e = std::min(e, o.full_well_e);
        double v = std::floor(o.black_level_dn + o.conversion_gain_dn_per_e * (e + rng.normal(0.0, o.read_noise_e)) + 0.5);
        if (v >= adc_max) sat = true;
        v = std::clamp(v, 0.0, adc_max);
        f.dn[k] = static_cast<std::uint16_t>(v);
        clipped = clipped || sat;
      }
      f.saturated[i] = clipped ? 1 : 0;
    }
  });
  return f;
}

ApsRecorder::ApsRecorder(const ApsOptions& options, std::int64_t first_exposure_ns) : sensor_(options), first_ns_(first_exposure_ns) {}

std::int64_t ApsRecorder::exposureStartNs(std::uint64_t k) const {
  return first_ns_ + std::llround(static_cast<double>(k) * kNsPerSecond / sensor_.options().frame_rate_hz);
}

std::vector<std::int64_t> ApsRecorder::subFrameTimes(std::int64_t from_ns, std::int64_t to_ns) const {
  std::vector<std::int64_t> times;
  const int n = sensor_.options().sub_frames_per_exposure;
  for (std::uint64_t k = 0;; ++k) {
    const std::int64_t a = exposureStartNs(k), b = exposureEndNs(k);
    if (a > to_ns) break;
    if (n == 0) {
      if (a >= from_ns) times.push_back(a);
      continue;
    }
    for (int j = 0; j <= n; ++j) {
      const std::int64_t t = a + (b - a) * j / n;
      if (t >= from_ns && t <= to_ns) times.push_back(t);
    }
  }
  return times;
}

void ApsRecorder::addSubFrame(const std::vector<float>& lux, std::int64_t t_ns) {
  if (have_last_ && t_ns <= last_t_ns_)
    throw InputError(fmt::format("APS sub-frame time {} ns is not after the previous one's {} ns", t_ns, last_t_ns_));
  if (sensor_.options().sub_frames_per_exposure == 0) {
    addHeldInstant(lux, t_ns);
  } else {
    addToExposures(lux, t_ns);
  }
  last_ = lux;
  last_t_ns_ = t_ns;
  have_last_ = true;
}

// One instant per exposure, its start, held over the whole exposure: the frame there, or the two
// around it interpolated when none was rendered there (a stream that begins after an exposure's
// start cannot read that exposure out). The start rather than the middle, so that an exposure at
// a multiple of the render interval costs no render of its own.
void ApsRecorder::addHeldInstant(const std::vector<float>& lux, std::int64_t t_ns) {
  for (;;) {
    const std::int64_t start = exposureStartNs(next_);
    if (t_ns < start) break;
    if (t_ns == start) {
      done_.push_back(sensor_.readOut(lux, start, next_));
    } else if (have_last_ && last_t_ns_ < start) {
      const auto f = static_cast<float>(static_cast<double>(start - last_t_ns_) / static_cast<double>(t_ns - last_t_ns_));
      std::vector<float> held(lux.size());
      for (std::size_t i = 0; i < held.size(); ++i) held[i] = last_[i] + f * (lux[i] - last_[i]);
      done_.push_back(sensor_.readOut(held, start, next_));
    }
    ++next_;
  }
}

void ApsRecorder::addToExposures(const std::vector<float>& lux, std::int64_t t_ns) {
  for (;;) {
    if (!open_) {
      const std::int64_t start = exposureStartNs(next_);
      if (t_ns < start) break;  // before the next exposure: nothing to integrate yet
      open_ = std::make_unique<ExposureIntegrator>(start, exposureEndNs(next_), lux.size());
      // The exposure opens between the previous sub-frame and this one: the previous one bounds
      // its start (a stream that begins after an exposure's start cannot read that exposure out).
      if (have_last_) open_->add(last_, last_t_ns_);
    }
    open_->add(lux, t_ns);
    if (!open_->complete()) break;
    done_.push_back(sensor_.readOut(open_->meanLux(), open_->startNs(), next_));
    open_.reset();
    ++next_;
  }
}

void ExposureIntegrator::writeState(std::ostream& out) const {
  StateWriter w(out);
  w.tag("LEOEXP01");
  w.value(t_start_ns_);
  w.value(t_end_ns_);
  w.value(last_t_ns_);
  w.value(have_last_);
  w.value(started_);
  w.value<std::uint64_t>(lux_seconds_.size());
  w.vector(lux_seconds_);
  w.value<std::uint64_t>(last_.size());
  w.vector(last_);
}

ExposureIntegrator ExposureIntegrator::readState(std::istream& in, const std::string& what) {
  StateReader r(in, what);
  r.tag("LEOEXP01");
  const auto start = r.value<std::int64_t>(), end = r.value<std::int64_t>();
  if (end <= start) r.fail("empty exposure");
  ExposureIntegrator e(start, end, 0);
  e.last_t_ns_ = r.value<std::int64_t>();
  e.have_last_ = r.value<bool>();
  e.started_ = r.value<bool>();
  e.lux_seconds_ = r.vector<double>(r.value<std::uint64_t>());
  e.last_ = r.vector<float>(r.value<std::uint64_t>());
  return e;
}

void ApsRecorder::writeState(std::ostream& out) const {
  if (!done_.empty()) throw std::logic_error("ApsRecorder::writeState with frames not yet taken");
  StateWriter w(out);
  w.tag("LEOAPS01");
  w.value(first_ns_);
  w.value(next_);
  w.value(have_last_);
  w.value(last_t_ns_);
  w.value<std::uint64_t>(last_.size());
  w.vector(last_);
  w.value(static_cast<bool>(open_));
  if (open_) open_->writeState(out);
}

void ApsRecorder::readState(std::istream& in, const std::string& what) {
  StateReader r(in, what);
  r.tag("LEOAPS01");
  if (r.value<std::int64_t>() != first_ns_) r.fail("the first exposure differs");
  next_ = r.value<std::uint64_t>();
  have_last_ = r.value<bool>();
  last_t_ns_ = r.value<std::int64_t>();
  last_ = r.vector<float>(r.value<std::uint64_t>());
  open_.reset();
  if (r.value<bool>()) open_ = std::make_unique<ExposureIntegrator>(ExposureIntegrator::readState(in, what));
  done_.clear();
}

std::vector<ApsFrame> ApsRecorder::takeFrames() {
  std::vector<ApsFrame> out;
  out.swap(done_);
  return out;
}

}  // namespace leo::eventcam
