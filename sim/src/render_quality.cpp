#include "leo/sim/render_quality.h"

#include "leo/eventcam/optics.h"

namespace leo::sim {

double dvsLogFloorCdM2(const Scenario& s) {
  const double lux_per_cd_m2 = eventcam::sensorIlluminanceLux(1.0, s.optics.f_number, s.optics.transmission, 1.0);
  return s.dvs.dark_illuminance_lux / lux_per_cd_m2;
}

render::RenderOptions renderOptionsFor(const Scenario& s, const RunOptions& o) {
  render::RenderOptions ro;
  ro.samples_per_pixel = o.samples_per_pixel;
  ro.sampler = o.sampler;
  ro.adaptive = o.adaptive_sampling;
  if (ro.adaptive.enabled && ro.adaptive.log_floor_cd_m2 == 0.0) ro.adaptive.log_floor_cd_m2 = dvsLogFloorCdM2(s);
  ro.max_depth = o.max_depth;
  ro.seed = s.seed;
  ro.threads = o.threads;
  return ro;
}

std::string samplerName(render::SamplerKind kind) { return kind == render::SamplerKind::kSobol ? "sobol" : "independent"; }

nlohmann::json renderQualityJson(const RunOptions& o) {
  nlohmann::json j = {{"samples_per_pixel", o.samples_per_pixel}, {"sampler", samplerName(o.sampler)}, {"max_depth", o.max_depth}};
  const render::AdaptiveSamplingOptions& a = o.adaptive_sampling;
  if (a.enabled)
    j["adaptive_sampling"] = {{"min_samples_per_pixel", a.min_samples_per_pixel},
                              {"max_samples_per_pixel", a.max_samples_per_pixel},
                              {"target_log_error", a.target_log_error},
                              {"log_floor_cd_m2", a.log_floor_cd_m2 == 0.0 ? nlohmann::json("dvs_dark_level") : nlohmann::json(a.log_floor_cd_m2)}};
  else
    j["adaptive_sampling"] = nullptr;
  return j;
}

}  // namespace leo::sim
