#pragma once
// The augmentation keys: `mockup.augmentation` in a scene (the panels' materials, which one is worn
// and where), and the choice alone, which dataset sequences make on top of their scenario's panels.
#include <string>

#include "leo/sim/bench/bench_scene.h"
#include "leo/sim/config/config_reader.h"

namespace leo::sim {

Augmentation readAugmentation(ConfigReader r);

// Reads panel_key (none, or one of a.panels) and placement_key (around_port, replace_mylar) and
// makes that choice on `a`; a panel named where none is described fails saying how to combine files.
void readAugmentationChoice(ConfigReader& r, const std::string& panel_key, const std::string& placement_key, Augmentation& a);

}  // namespace leo::sim
