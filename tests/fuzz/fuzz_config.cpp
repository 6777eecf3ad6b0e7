// The YAML config reader: any text gives a tree or a ConfigError (an InputError), nothing else.
#include <cstddef>
#include <cstdint>
#include <string>

#include "leo/core/error.h"
#include "leo/sim/config/config_node.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto root = leo::sim::parseConfigText(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
    leo::sim::rejectUnusedKeys(*root);  // walks the whole tree (nothing is used: the first key is refused)
  } catch (const leo::InputError&) {
  }
  return 0;
}
