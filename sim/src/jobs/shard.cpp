#include "leo/sim/jobs/shard.h"

#include <fmt/format.h>

#include <cstdio>

#include "leo/core/error.h"

namespace leo::sim {

void Shard::check() const {
  if (count < 1 || index < 0 || index >= count)
    throw InputError(fmt::format("--shard: expected i/n with 0 <= i < n, got {}/{}", index, count));
}

Shard parseShard(const std::string& text) {
  Shard s;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &s.index, &slash, &s.count, &extra) != 3 || slash != '/')
    throw InputError("--shard: expected i/n (for example 0/4), got '" + text + "'");
  s.check();
  return s;
}

}  // namespace leo::sim
