#pragma once
// Batches of events into eventBefore order. The order's four keys (time, row, column, polarity) pack
// into one 64-bit integer whenever the batch spans less than 2^45 ns on a DAVIS-sized sensor, and a
// least-significant-digit radix sort over the key's significant bytes then takes a few linear passes.
// A comparison sort of a frame's few hundred events in random time order mispredicts about every
// other branch: 2.5x slower at 400 events, 4x at 30,000. Neither the standard library nor a Debian
// package the project already uses has a radix sort.
#include <cstdint>
#include <vector>

#include "leo/eventcam/event.h"

namespace leo::eventcam {

class EventSorter {
 public:
  // Sorts [first, last) by eventBefore for a width × height sensor; events equal under it (the same
  // time, pixel and polarity) keep their order. The scratch buffers stay for the next batch.
  void sort(Event* first, Event* last, int width, int height);

 private:
  std::vector<std::uint64_t> keys_, keys_out_;
  std::vector<Event> events_out_;
};

}  // namespace leo::eventcam
