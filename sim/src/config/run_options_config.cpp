// YAML → RunOptions: the keys are the options structs' own (their visit()), read and checked by
// option_reader.h.
#include "leo/sim/config/run_options_config.h"

#include "leo/sim/config/option_reader.h"

namespace leo::sim {

void readRunOptions(ConfigReader& r, RunOptions& o) {
  if (r.has("adaptive_sampling")) {
    // Writing the section turns adaptive sampling on unless it says `enabled: false`; a floor of 0
    // (the default, as the manifest records it) is the DVS's dark level.
    o.adaptive_sampling.enabled = true;
    ConfigReader a = r.section("adaptive_sampling");
    if (a.has("log_floor_cd_m2") && !(a.requiredNumber("log_floor_cd_m2") >= 0.0))
      a.fail("log_floor_cd_m2", "a luminance >= 0 (0, or left out: the DVS's dark level)");
  }
  readOptions(r, o);
}

}  // namespace leo::sim
