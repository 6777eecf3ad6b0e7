// YAML → detect::DetectionOptions: the keys are the options structs' own (their visit()), read and
// checked by option_reader.h; configs/README.md's table is generated from the same declarations.
#include "leo/sim/config/detection_config.h"

#include "leo/sim/config/option_reader.h"

namespace leo::sim {

detect::DetectionOptions readDetection(ConfigReader det, const DockingPortGeometry& port, std::uint64_t seed,
                                       std::optional<std::filesystem::path>& model) {
  detect::DetectionOptions d;
  d.ring_radius_m = port.ring_radius_m;
  d.markers.radius_m = port.marker_radius_m;
  d.markers.angles_deg = port.marker_angles_deg;
  d.markers.length_m = port.marker_length_m;
  d.markers.width_m = port.marker_width_m;
  if (det.has("model")) {
    const std::filesystem::path file = det.requiredPath("model");
    if (!std::filesystem::is_regular_file(file)) det.fail("model", "an existing ring-filter model file (" + file.string() + " is missing)");
    model = file;
  }
  readOptions(det, d);
  d.ransac.seed = seed;
  return d;
}

}  // namespace leo::sim
