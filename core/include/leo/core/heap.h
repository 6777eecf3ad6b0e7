#pragma once
// leosim allocates and frees large buffers many times a second: rendered frames, sensor planes, the
// ring filter's activations (several MiB per layer, per window). glibc serves every block over
// 128 KiB from fresh mmap pages and hands freed memory at the heap's top back to the kernel, so each
// such buffer costs its page faults again; on these VMs the faults were 80 % of the ring filter's
// time (40 ms a window; 7.9 ms with the memory kept for reuse).
namespace leo {

// Keeps freed memory in the process for the next allocation: blocks up to 32 MiB come from the
// heap, and up to 128 MiB of free memory at its top is kept (glibc's mallopt M_MMAP_THRESHOLD and
// M_TRIM_THRESHOLD). Programs call it once, first thing; it changes no result, only speed.
void keepFreedMemoryForReuse();

}  // namespace leo
