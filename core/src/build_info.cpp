#include "leo/core/build_info.h"

#include <sstream>

#include "build_info_generated.h"
#include "git_hash.h"

namespace leo {

const BuildInfo& buildInfo() {
  static const BuildInfo info = [] {
    BuildInfo b{LEOSIM_VERSION, LEOSIM_GIT_HASH, LEOSIM_BUILD_TYPE, {}};
    // "name=version;name=version", assembled in CMake where the versions are known.
    std::stringstream list(LEOSIM_DEPENDENCY_VERSIONS);
    std::string item;
    while (std::getline(list, item, ';')) {
      const auto eq = item.find('=');
      if (eq != std::string::npos) b.dependencies.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    }
    return b;
  }();
  return info;
}

std::string versionText() {
  const BuildInfo& b = buildInfo();
  std::string text = "leosim " + b.version + " (git " + b.git_hash + ", " + b.build_type + ")\n";
  for (const auto& [name, version] : b.dependencies) text += "  " + name + " " + version + "\n";
  return text;
}

}  // namespace leo
