#pragma once
// A run's render quality (samples, sampler, adaptive sampling) turned into the renderer's options,
// with the adaptive stop's log floor taken from the scenario's sensor when the config leaves it out.
#include <nlohmann/json.hpp>

#include "leo/render/path_tracer.h"
#include "leo/sim/run/run_options.h"
#include "leo/sim/config/scenario.h"

namespace leo::sim {

// The scene luminance whose sensor-plane illuminance on the optical axis equals the DVS's dark
// illuminance: below it the pixel's log response flattens, so relative render noise there is unseen.
double dvsLogFloorCdM2(const Scenario& scenario);

render::RenderOptions renderOptionsFor(const Scenario& scenario, const RunOptions& run);

// What a manifest, a resume key and a summary record of the quality.
nlohmann::json renderQualityJson(const RunOptions& run);
std::string samplerName(render::SamplerKind kind);
std::string lightSamplingName(render::LightSampling kind);

}  // namespace leo::sim
