#pragma once
// What produced a result: leosim's version, the git commit it was built from, and the versions of
// the libraries it was built against (recorded in every run manifest and printed by --version).
#include <string>
#include <utility>
#include <vector>

namespace leo {

struct BuildInfo {
  std::string version;
  std::string git_hash;
  std::string build_type;
  std::vector<std::pair<std::string, std::string>> dependencies;  // name → version
};

const BuildInfo& buildInfo();
std::string versionText();  // multi-line, for `leosim --version`

}  // namespace leo
