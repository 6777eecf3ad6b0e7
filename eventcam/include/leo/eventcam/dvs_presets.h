#pragma once
// v2e's two DVS parameter sets (its --dvs_params clean / noisy, v2ecore/emulator.py set_dvs_params),
// in leosim's sensor keys, for users moving from v2e. Like v2e's option they override the sensor
// file's thresholds, mismatch, photoreceptor cutoff, leak, shot noise and refractory period and
// leave the rest.
#include <string>
#include <vector>

#include "leo/eventcam/dvs.h"

namespace leo::eventcam {

// "v2e-clean" or "v2e-noisy"; throws InputError listing the names for any other.
DvsOptions withDvsPreset(DvsOptions options, const std::string& name);
const std::vector<std::string>& dvsPresetNames();

}  // namespace leo::eventcam
