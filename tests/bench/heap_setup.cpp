// The benchmarks time what leosim runs, with the heap settings its command line sets first
// (leo/core/heap.h); benchmark_main owns main(), so they are set before it, at static initialisation.
#include "leo/core/heap.h"

namespace {
const bool kHeapSet = (leo::keepFreedMemoryForReuse(), true);
}  // namespace
