#include "leo/sim/io/folder_name.h"

#include <algorithm>
#include <cctype>

namespace leo::sim {

bool isFolderName(const std::string& name) {
  if (name.empty() || name.size() > 100 || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'; });
}

}  // namespace leo::sim
