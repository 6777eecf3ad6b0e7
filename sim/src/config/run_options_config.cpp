#include "leo/sim/config/run_options_config.h"

namespace leo::sim {

void readRunOptions(ConfigReader& r, RunOptions& o) {
  o.start_s = r.number("start_s", o.start_s);
  o.end_s = r.number("end_s", o.end_s);
  o.render_rate_hz = r.number("render_rate_hz", o.render_rate_hz);
  o.samples_per_pixel = r.integer("samples_per_pixel", o.samples_per_pixel);
  o.max_depth = r.integer("max_depth", o.max_depth);
  o.write_frames = r.boolean("write_frames", o.write_frames);
  r.check(o);
}

}  // namespace leo::sim
