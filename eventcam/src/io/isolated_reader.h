#pragma once
// Runs a file reader in a child process, for libraries that cannot be trusted with a corrupt file
// (libhdf5; ROS's bag library, which trusts a file's lengths and offsets).
//
// libhdf5 1.10.8 (Debian 12) has failures no check before it can rule out: fuzzing found it copying
// from NULL after a failed allocation (twice, in two places), and looping without end on a cycle in
// a local heap's free list, allocating until the machine's memory is gone. In a child those are a
// signal, a failed allocation under the child's memory limit, or silence past the progress timeout;
// the parent turns each into an InputError naming the file and never sees the damage.
//
// The work reports progress with heartbeat() (each chunk, each slab of rows): the timeout counts
// from the last one, so a large file reads as long as it needs and a loop is stopped.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "leo/eventcam/event.h"
#include "leo/eventcam/io/event_files.h"

namespace leo::eventcam {

struct IsolationLimits {
  std::size_t memory_bytes = std::size_t{4} << 30;  // the child's address space beyond what it inherits (not under ASan)
  double silence_s = 30.0;                          // the longest the child may run without a heartbeat
  std::string library = "the HDF5 library";         // who read the file, for the messages of a child that failed
};

// Inside the work: progress made, and bytes for the parent, streamed as they are read so that the
// child holds one slab at a time (each call also counts as progress).
void heartbeat();
void sendToParent(const void* data, std::size_t bytes);

struct IsolatedResult {
  std::string streamed;  // every sendToParent's bytes, in order
  std::string returned;  // what work() returned
};

// work() runs in a child; an InputError it throws comes back as the same InputError. Anything else
// (a signal, an exit, exhausted memory, the timeout) is an InputError "`what`: <reason>". Where
// fork() is not possible, work() runs here.
IsolatedResult runIsolated(const std::function<std::string()>& work, const IsolationLimits& limits, const std::string& what);

// An event reader in a child: read() streams its events to the parent (sendToParent, whole Event
// records) and returns the sensor size, which lands in *info.
EventStream readEventsIsolated(const std::function<EventFileInfo()>& read, const IsolationLimits& limits, const std::string& what,
                               EventFileInfo* info);

}  // namespace leo::eventcam
