#include "leo/eventcam/event_sort.h"

#include <algorithm>
#include <array>
#include <utility>

namespace leo::eventcam {
namespace {

// How many bits v needs (0 for 0).
int bitsFor(std::uint64_t v) {
  int bits = 0;
  while (bits < 64 && (v >> bits) != 0) ++bits;
  return bits;
}

}  // namespace

void EventSorter::sort(Event* first, Event* last, int width, int height) {
  const auto n = static_cast<std::size_t>(last - first);
  if (n < 2) return;
  const auto [earliest, latest] = std::minmax_element(first, last, [](const Event& a, const Event& b) { return a.t_ns < b.t_ns; });
  const auto t_min = static_cast<std::uint64_t>(earliest->t_ns);
  const int x_bits = bitsFor(static_cast<std::uint64_t>(std::max(width - 1, 0)));
  const int y_bits = bitsFor(static_cast<std::uint64_t>(std::max(height - 1, 0)));
  const int t_bits = bitsFor(static_cast<std::uint64_t>(latest->t_ns) - t_min);  // two's complement: right for any int64 pair
  const int key_bits = t_bits + y_bits + x_bits + 1;
  if (key_bits > 64 || n > UINT32_MAX) {
    std::stable_sort(first, last, eventBefore);
    return;
  }
  keys_.resize(n);
  keys_out_.resize(n);
  events_out_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Event& e = first[i];
    keys_[i] = (static_cast<std::uint64_t>(e.t_ns) - t_min) << (y_bits + x_bits + 1) | std::uint64_t{e.y} << (x_bits + 1) |
               std::uint64_t{e.x} << 1 | static_cast<std::uint64_t>(e.polarity > 0);
  }
  // Every byte's histogram in one pass; a byte that all keys share needs no pass of its own.
  const int bytes = (key_bits + 7) / 8;
  std::array<std::array<std::uint32_t, 256>, 8> count{};
  for (const std::uint64_t key : keys_)
    for (int b = 0; b < bytes; ++b) ++count[static_cast<std::size_t>(b)][(key >> (8 * b)) & 0xff];
  Event* events = first;
  Event* events_out = events_out_.data();
  std::uint64_t* keys = keys_.data();
  std::uint64_t* keys_out = keys_out_.data();
  for (int b = 0; b < bytes; ++b) {
    auto& start = count[static_cast<std::size_t>(b)];
    const int shift = 8 * b;
    if (start[(keys[0] >> shift) & 0xff] == n) continue;
    std::uint32_t offset = 0;
    for (auto& bucket : start) offset += std::exchange(bucket, offset);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t to = start[(keys[i] >> shift) & 0xff]++;
      keys_out[to] = keys[i];
      events_out[to] = events[i];
    }
    std::swap(keys, keys_out);
    std::swap(events, events_out);
  }
  if (events != first) std::copy(events, events + n, first);
}

}  // namespace leo::eventcam
