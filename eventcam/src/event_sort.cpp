#include "leo/eventcam/event_sort.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace leo::eventcam {
namespace {

// How many bits v needs (0 for 0).
int bitsFor(std::uint64_t v) {
  int bits = 0;
  while (bits < 64 && (v >> bits) != 0) ++bits;
  return bits;
}

// At most 2048 counters a pass: a frame's span of up to 4 ms (22 bits of ns) in two passes.
constexpr int kMaxDigitBits = 11;
// Below this many events a comparison sort is as quick as the passes' counters.
constexpr std::size_t kComparisonSortMax = 64;

// Events of one nanosecond, rare outside made-up batches, into row, column and polarity order among
// themselves; the time order around them is already right.
void orderTies(Event* first, Event* last) {
  for (Event* i = first; i < last;) {
    Event* j = i + 1;
    while (j < last && j->t_ns == i->t_ns) ++j;
    if (j - i > 1) std::stable_sort(i, j, eventBefore);
    i = j;
  }
}

}  // namespace

void EventSorter::sort(Event* first, Event* last) {
  const auto n = static_cast<std::size_t>(last - first);
  if (n < 2) return;
  if (n <= kComparisonSortMax || n > std::numeric_limits<std::uint32_t>::max()) {
    std::stable_sort(first, last, eventBefore);
    return;
  }
  const auto [earliest, latest] = std::minmax_element(first, last, [](const Event& a, const Event& b) { return a.t_ns < b.t_ns; });
  // Offsets from the earliest in two's complement: right for any int64 pair.
  const auto t_min = static_cast<std::uint64_t>(earliest->t_ns);
  const int span_bits = bitsFor(static_cast<std::uint64_t>(latest->t_ns) - t_min);
  const int passes = (span_bits + kMaxDigitBits - 1) / kMaxDigitBits;
  const int digit_bits = passes > 0 ? (span_bits + passes - 1) / passes : 0;  // as few counters as the passes allow
  const std::size_t digits = std::size_t{1} << digit_bits;
  auto digitOf = [&](const Event& e, int pass) {
    return static_cast<std::size_t>(((static_cast<std::uint64_t>(e.t_ns) - t_min) >> (digit_bits * pass)) & (digits - 1));
  };
  counts_.assign(static_cast<std::size_t>(passes) * digits, 0);
  for (const Event* e = first; e < last; ++e)
    for (int p = 0; p < passes; ++p) ++counts_[static_cast<std::size_t>(p) * digits + digitOf(*e, p)];
  // Least significant digit first, each pass stable, so that events of one time keep the order they
  // came in. (Scattered straight from the emulator's row buffers, the first pass made the frame 2-3 %
  // slower than copying the rows together first.)
  scratch_.resize(n);
  Event* from = first;
  Event* to = scratch_.data();
  for (int p = 0; p < passes; ++p) {
    std::uint32_t* const start = counts_.data() + static_cast<std::size_t>(p) * digits;
    std::uint32_t offset = 0;
    for (std::size_t d = 0; d < digits; ++d) offset += std::exchange(start[d], offset);
    for (std::size_t i = 0; i < n; ++i) to[start[digitOf(from[i], p)]++] = from[i];
    std::swap(from, to);
  }
  if (from != first) std::copy(from, from + n, first);
  orderTies(first, last);
}

}  // namespace leo::eventcam
