#pragma once
// The `sensor:` section's keys over a scenario's sensor fields: `optics`, `dvs` and `aps` (whose
// `enabled` belongs to the scenario, the rest to the APS model), each as its options struct declares
// them (leo/core/option_archive.h). The fields are references, so that the scenario's own
// defaults are the only ones.
#include "leo/eventcam/aps.h"
#include "leo/eventcam/dvs.h"
#include "leo/eventcam/optics.h"

namespace leo::sim {

struct ApsKeys {
  bool& enabled;
  eventcam::ApsOptions& aps;
  template <class Archive>
  void visit(Archive& a) {
    a("enabled", enabled, "APS frames, and the saturation analysis on them");
    a.inlined(aps);
    // Its pixels are the camera's: the pitch is camera.pixel_pitch_um (the loader refuses another).
    a.formerly("pixel_pitch_m", aps.pixel_pitch_m, 1.0, "camera.pixel_pitch_um (the APS's pixels are the camera's)");
  }
};

struct SensorKeys {
  eventcam::OpticsOptions& optics;
  eventcam::DvsOptions& dvs;
  bool& aps_enabled;
  eventcam::ApsOptions& aps;
  template <class Archive>
  void visit(Archive& a) {
    a.section("optics", optics, "the lens between the scene and the sensor (its f-number is the camera's)");
    a.section("dvs", dvs, "the DAVIS 346's event pixels");
    ApsKeys aps_keys{aps_enabled, aps};
    a.section("aps", aps_keys, "the DAVIS 346's frames");
  }
};

}  // namespace leo::sim
