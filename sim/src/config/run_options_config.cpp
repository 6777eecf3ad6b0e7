#include "leo/sim/config/run_options_config.h"

#include "leo/sim/run/render_quality.h"

namespace leo::sim {

void readRunOptions(ConfigReader& r, RunOptions& o) {
  o.start_s = r.number("start_s", o.start_s);
  o.end_s = r.number("end_s", o.end_s);
  const std::string sampling = r.choice("time_sampling", o.sampling.adaptive ? "adaptive" : "fixed", {"fixed", "adaptive"});
  o.sampling.adaptive = sampling == "adaptive";
  o.sampling.rate_hz = r.number("render_rate_hz", o.sampling.rate_hz);
  o.sampling.min_rate_hz = r.number("min_rate_hz", o.sampling.min_rate_hz);
  o.sampling.max_rate_hz = r.number("max_rate_hz", o.sampling.max_rate_hz);
  o.sampling.max_log_change = r.number("max_log_change", o.sampling.max_log_change);
  o.sampling.quantile = r.number("change_quantile", o.sampling.quantile);
  o.samples_per_pixel = r.integer("samples_per_pixel", o.samples_per_pixel);
  const std::string sampler = r.choice("sampler", o.sampler == render::SamplerKind::kSobol ? "sobol" : "independent", {"independent", "sobol"});
  o.sampler = sampler == "sobol" ? render::SamplerKind::kSobol : render::SamplerKind::kIndependent;
  const std::string lights = r.choice("light_sampling", lightSamplingName(o.light_sampling), {"power", "all", "all_at_first_vertex"});
  o.light_sampling = lights == "all" ? render::LightSampling::kAll
                     : lights == "all_at_first_vertex" ? render::LightSampling::kAllAtFirstVertex
                                                       : render::LightSampling::kPower;
  if (r.has("adaptive_sampling")) {
    ConfigReader a = r.section("adaptive_sampling");
    render::AdaptiveSamplingOptions& ad = o.adaptive_sampling;
    ad.enabled = a.boolean("enabled", true);
    ad.min_samples_per_pixel = a.integer("min_samples_per_pixel", ad.min_samples_per_pixel);
    ad.max_samples_per_pixel = a.integer("max_samples_per_pixel", ad.max_samples_per_pixel);
    ad.target_log_error = a.number("target_log_error", ad.target_log_error);
    ad.log_floor_cd_m2 = a.number("log_floor_cd_m2", ad.log_floor_cd_m2);
    if (a.has("log_floor_cd_m2") && !(ad.log_floor_cd_m2 > 0.0)) a.fail("log_floor_cd_m2", "a luminance > 0 (leave it out to take the DVS's dark level)");
  }
  o.max_depth = r.integer("max_depth", o.max_depth);
  o.write_frames = r.boolean("write_frames", o.write_frames);
  o.write_animation = r.boolean("write_animation", o.write_animation);
  o.segment_s = r.number("segment_s", o.segment_s);
  if (r.has("event_formats")) {
    o.event_formats = r.strings("event_formats", {});
    for (const auto& f : o.event_formats)
      if (f != "txt" && f != "npy" && f != "aedat4")
        r.failAtField("event_formats", "a list of txt, npy, aedat4 (events.h5 is always written)", "'" + f + "'");
  }
  r.check(o);
}

}  // namespace leo::sim
