#pragma once
// Names that become folder names (study qualities, benchmark scenarios): letters, digits, '_', '-'
// and '.', at most 100 characters, never "." or "..", so a name cannot climb out of its folder.
#include <string>

namespace leo::sim {

bool isFolderName(const std::string& name);

}  // namespace leo::sim
