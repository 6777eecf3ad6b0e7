#pragma once
// One DVS event. Time in integer nanoseconds (DESIGN.md); files convert to what their format defines.
#include <cstdint>
#include <vector>

namespace leo::eventcam {

enum class EventLabel : std::uint8_t { kSignal = 0, kLeak = 1, kShot = 2, kHot = 3 };

struct Event {
  std::int64_t t_ns = 0;
  std::uint16_t x = 0, y = 0;
  std::int8_t polarity = 1;  // +1 ON (brighter), -1 OFF
  EventLabel label = EventLabel::kSignal;
  bool operator==(const Event& o) const { return t_ns == o.t_ns && x == o.x && y == o.y && polarity == o.polarity && label == o.label; }
};

// Total order (time, then row, column, polarity): sorting is deterministic whatever the thread count.
inline bool eventBefore(const Event& a, const Event& b) {
  if (a.t_ns != b.t_ns) return a.t_ns < b.t_ns;
  if (a.y != b.y) return a.y < b.y;
  if (a.x != b.x) return a.x < b.x;
  return a.polarity < b.polarity;
}

using EventStream = std::vector<Event>;

}  // namespace leo::eventcam
