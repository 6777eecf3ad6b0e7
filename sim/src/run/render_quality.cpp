#include "leo/sim/run/render_quality.h"

#include "leo/eventcam/optics.h"

namespace leo::sim {

double dvsLogFloorCdM2(const Scenario& s) {
  const double lux_per_cd_m2 = eventcam::sensorIlluminanceLux(1.0, s.optics.f_number, s.optics.transmission, 1.0);
  return s.dvs.darkIlluminanceLux() / lux_per_cd_m2;
}

render::RenderOptions renderOptionsFor(const Scenario& s, const RunOptions& o) {
  render::RenderOptions ro;
  ro.samples_per_pixel = o.samples_per_pixel;
  ro.sampler = o.sampler;
  ro.light_sampling = o.light_sampling;
  ro.adaptive = o.adaptive_sampling;
  if (ro.adaptive.enabled && ro.adaptive.log_floor_cd_m2 == 0.0) ro.adaptive.log_floor_cd_m2 = dvsLogFloorCdM2(s);
  ro.max_depth = o.max_depth;
  ro.diffuse_filter_radius_px = o.diffuse_filter_radius_px;
  ro.diffuse_filter_path_share = o.diffuse_filter_path_share;
  ro.seed = o.render_seed != 0 ? o.render_seed : s.seed;
  ro.threads = o.threads;
  return ro;
}

std::string samplerName(render::SamplerKind kind) { return kind == render::SamplerKind::kSobol ? "sobol" : "independent"; }
std::string lightSamplingName(render::LightSampling kind) {
  switch (kind) {
    case render::LightSampling::kAll: return "all";
    case render::LightSampling::kAllAtFirstVertex: return "all_at_first_vertex";
    case render::LightSampling::kEstimated: return "estimated";
    case render::LightSampling::kPower: break;
  }
  return "power";
}

nlohmann::json renderQualityJson(const RunOptions& o) {
  nlohmann::json j = {{"samples_per_pixel", o.samples_per_pixel},
                      {"sampler", samplerName(o.sampler)},
                      {"light_sampling", lightSamplingName(o.light_sampling)},
                      {"max_depth", o.max_depth}};
  const render::AdaptiveSamplingOptions& a = o.adaptive_sampling;
  if (a.enabled)
    j["adaptive_sampling"] = {
        {"min_samples_per_pixel", a.min_samples_per_pixel},
        {"max_samples_per_pixel", a.max_samples_per_pixel},
        {"target_log_error", a.target_log_error},
        {"log_floor_cd_m2", a.log_floor_cd_m2 == 0.0 ? nlohmann::json("dvs_dark_level") : nlohmann::json(a.log_floor_cd_m2)}};
  else
    j["adaptive_sampling"] = nullptr;
  // Only when set, so that frames cached before the key existed keep their identity.
  if (o.render_seed != 0) j["render_seed"] = o.render_seed;
  // Only when on, so that frames cached before the filter existed keep their identity.
  if (o.diffuse_filter_radius_px > 0) {
    j["diffuse_filter_radius_px"] = o.diffuse_filter_radius_px;
    j["diffuse_filter_path_share"] = o.diffuse_filter_path_share;
  }
  return j;
}

}  // namespace leo::sim
