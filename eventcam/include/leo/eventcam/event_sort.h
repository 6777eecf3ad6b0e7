#pragma once
// Batches of events into eventBefore order. A least-significant-digit radix sort on the time alone,
// in 11-bit digits: a frame's span of a few milliseconds takes two passes (the radix sort over the
// packed time, row, column and polarity key took five byte passes, and a comparison sort of a frame's
// few hundred events in random time order mispredicts about every other branch). Each pass is stable,
// so events of one nanosecond come out in the order they went in; those, rare outside made-up batches,
// are then put in row, column and polarity order among themselves. Neither the standard library nor
// a Debian package the project uses has a radix sort.
#include <cstdint>
#include <vector>

#include "leo/eventcam/event.h"

namespace leo::eventcam {

class EventSorter {
 public:
  // Sorts [first, last) by eventBefore; events equal under it (the same time, pixel and polarity)
  // keep their order. The scratch buffers stay for the next batch.
  void sort(Event* first, Event* last);

 private:
  std::vector<std::uint32_t> counts_;
  std::vector<Event> scratch_;
};

}  // namespace leo::eventcam
