#include "leo/core/heap.h"

#include <malloc.h>

namespace leo {

void keepFreedMemoryForReuse() {
  // 32 MiB is the largest threshold glibc accepts on 64-bit (half its per-thread heap size). Set
  // values also turn off glibc's own adjustment of both.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
}

}  // namespace leo
