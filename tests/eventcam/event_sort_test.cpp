// The event batch sort against the definition of the order: std::stable_sort by
// eventBefore, event for event, labels included (they tell equal events apart, so the comparison
// checks stability too).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "leo/core/rng.h"
#include "leo/eventcam/event_sort.h"

namespace leo::eventcam {
namespace {

std::vector<Event> randomEvents(std::size_t n, std::int64_t t_lo, std::uint64_t t_span, int width, int height, RandomSequence& rng) {
  std::vector<Event> events(n);
  for (Event& e : events) {
    e.t_ns = t_lo + static_cast<std::int64_t>(rng.uniformInt(t_span));
    e.x = static_cast<std::uint16_t>(rng.uniformInt(static_cast<std::uint64_t>(width)));
    e.y = static_cast<std::uint16_t>(rng.uniformInt(static_cast<std::uint64_t>(height)));
    e.polarity = rng.uniform() < 0.5 ? 1 : -1;
    e.label = static_cast<EventLabel>(rng.uniformInt(4));
  }
  return events;
}

void expectSortedAsStableSort(std::vector<Event> events, EventSorter& sorter) {
  std::vector<Event> want = events;
  std::stable_sort(want.begin(), want.end(), eventBefore);
  sorter.sort(events.data(), events.data() + events.size());
  ASSERT_EQ(events.size(), want.size());
  for (std::size_t i = 0; i < events.size(); ++i) ASSERT_EQ(events[i], want[i]) << "at " << i << " of " << events.size();
}

TEST(EventSorter, GivesTheStableOrderOfFrameBatches) {
  RandomSequence rng(11, RngStream::kTest);
  EventSorter sorter;  // one sorter throughout: its scratch buffers shrink and grow between batches
  for (const std::size_t n : {0, 1, 2, 3, 64, 65, 400, 880, 30000, 17}) {  // either side of the comparison sort's limit
    // A 2.5 ms frame, and a 300 ns one in which most events share their time with others.
    expectSortedAsStableSort(randomEvents(n, 1'000'000'000, 2'500'000, 346, 260, rng), sorter);
    expectSortedAsStableSort(randomEvents(n, 5'000, 300, 346, 260, rng), sorter);
  }
  // Ties on time, pixel and polarity alike: only the labels tell the events apart.
  expectSortedAsStableSort(randomEvents(5000, 0, 3, 2, 2, rng), sorter);
  // One instant for the whole batch: no pass at all, the order from the pixels alone.
  expectSortedAsStableSort(randomEvents(500, 7, 1, 346, 260, rng), sorter);
}

TEST(EventSorter, HandlesNegativeTimesLargeSensorsAndAnySpan) {
  RandomSequence rng(12, RngStream::kTest);
  EventSorter sorter;
  expectSortedAsStableSort(randomEvents(3000, -1'000'000, 2'000'000, 346, 260, rng), sorter);
  // A 2 s batch on the largest sensor: three passes.
  expectSortedAsStableSort(randomEvents(3000, 0, 2'000'000'000, 65535, 65535, rng), sorter);
  // Hours of events, and the whole int64 range: up to six passes.
  expectSortedAsStableSort(randomEvents(3000, 0, std::uint64_t{1} << 40, 65535, 65535, rng), sorter);
  std::vector<Event> extremes = randomEvents(1000, -(std::int64_t{1} << 62), std::uint64_t{1} << 63, 346, 260, rng);
  extremes[3].t_ns = std::numeric_limits<std::int64_t>::min();
  extremes[7].t_ns = std::numeric_limits<std::int64_t>::max();
  expectSortedAsStableSort(extremes, sorter);
}

}  // namespace
}  // namespace leo::eventcam
