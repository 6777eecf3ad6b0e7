#pragma once
// One share of a long job's items (dataset sequences, benchmark scenarios): shard i of n takes the
// items k with k mod n = i. Shards are disjoint and deterministic, so shards built into one folder
// (shared or copied together) give byte for byte what one build gives.
#include <cstddef>
#include <string>

namespace leo::sim {

struct Shard {
  int index = 0, count = 1;
  void check() const;  // InputError unless 0 <= index < count
  bool owns(std::size_t item) const { return static_cast<int>(item % static_cast<std::size_t>(count)) == index; }
};
Shard parseShard(const std::string& text);  // "i/n"; throws InputError

}  // namespace leo::sim
