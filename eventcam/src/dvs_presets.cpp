#include "leo/eventcam/dvs_presets.h"

#include <cmath>

#include "leo/core/error.h"

namespace leo::eventcam {

const std::vector<std::string>& dvsPresetNames() {
  static const std::vector<std::string> kNames{"v2e-clean", "v2e-noisy"};
  return kNames;
}

DvsOptions withDvsPreset(DvsOptions o, const std::string& name) {
  if (name == "v2e-clean") {
    o.threshold_on = o.threshold_off = 0.2;
    o.threshold_sigma = 0.02;
    o.lowpass = false;  // v2e: cutoff_hz 0
    o.leak_rate_hz = 0.0;
    o.leak_rate_sigma = 0.0;
    o.shot_noise_rate_hz = 0.0;
    o.refractory_s = 0.0;
    return o;
  }
  if (name == "v2e-noisy") {
    o.threshold_on = o.threshold_off = 0.2;
    o.threshold_sigma = 0.05;
    o.lowpass = true;
    o.lowpass_order = 1;
    o.cutoff_hz = 30.0;
    o.min_cutoff_hz = std::min(o.min_cutoff_hz, o.cutoff_hz);
    o.leak_rate_hz = 0.1;
    // v2e spreads leak rates log-normally over noise_rate_cov_decades = 0.1 decades: σ = 0.1 ln 10.
    o.leak_rate_sigma = 0.1 * std::log(10.0);
    o.shot_noise_rate_hz = 5.0;
    o.refractory_s = 0.0;
    return o;
  }
  std::string names;
  for (const auto& n : dvsPresetNames()) names += (names.empty() ? "" : ", ") + n;
  throw InputError("DVS preset: expected one of " + names + ", got '" + name + "'");
}

}  // namespace leo::eventcam
