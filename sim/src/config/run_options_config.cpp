#include "leo/sim/config/run_options_config.h"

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
  o.max_depth = r.integer("max_depth", o.max_depth);
  o.write_frames = r.boolean("write_frames", o.write_frames);
  o.write_animation = r.boolean("write_animation", o.write_animation);
  o.segment_s = r.number("segment_s", o.segment_s);
  if (r.has("event_formats")) {
    o.event_formats = r.strings("event_formats", {});
    for (const auto& f : o.event_formats)
      if (f != "txt" && f != "npy" && f != "aedat4") r.fail("event_formats", "a list of txt, npy, aedat4 (events.h5 is always written)");
  }
  r.check(o);
}

}  // namespace leo::sim
