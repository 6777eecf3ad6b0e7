// The bench's material names, apart from the scene builder so that reading a scenario does not
// link the renderer.
#include <string>
#include <vector>

#include "leo/sim/bench/bench_scene.h"

namespace leo::sim {

const std::vector<std::string>& benchMaterialNames() {
  static const std::vector<std::string> names{"black_wall", "port_body", "mylar", "retroreflective_tape", "aluminium", "white_paint"};
  return names;
}

}  // namespace leo::sim
