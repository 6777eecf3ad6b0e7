#pragma once
// The `detect:` keys (window, skeleton, ransac, refine, markers, tracker, region of interest, model),
// read over the detector's defaults, then checked at their file:line. The ring and marker geometry
// comes from the bench's port, RANSAC's seed from the scenario's.
#include <cstdint>
#include <filesystem>
#include <optional>

#include "leo/detect/pipeline.h"
#include "leo/sim/config/config_reader.h"
#include "leo/sim/bench/docking_port.h"

namespace leo::sim {

detect::DetectionOptions readDetection(ConfigReader det, const DockingPortGeometry& port, std::uint64_t seed,
                                       std::optional<std::filesystem::path>& model);

}  // namespace leo::sim
