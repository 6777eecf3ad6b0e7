#pragma once
// The HDF5 event reader's work, in the process that calls it: readEventsHdf5 runs it in a child
// (isolated_reader.h); the fuzz target runs it in a server process of its own, so that it sees a
// fault in leosim's code apart from one in libhdf5's.
#include <filesystem>

#include "leo/eventcam/io/event_files.h"

namespace leo::eventcam {

// Opens, checks and reads the file, handing the events over a slab at a time with sendToParent
// (dropped where there is no parent); returns the sensor size its attributes give, or `info`'s.
EventFileInfo readEventsHdf5InThisProcess(const std::filesystem::path& path, EventFileInfo info);

}  // namespace leo::eventcam
