#pragma once
// A read-only libhdf5 file driver that keeps every access inside the file as it is on disk.
//
// libhdf5 1.10.8 trusts the sizes a file's metadata states. A corrupt superblock extension or
// driver-info address raises the end of allocated space (EOA) past the file's end, after which a
// header may claim gigabytes that libhdf5 allocates and fills with zeros (the POSIX driver zero-fills
// reads past the end), or, when that allocation fails, its metadata accumulator keeps a NULL buffer
// and the next read copies from NULL. Found by fuzzing the event-file reader; every one was a crash
// or an out-of-memory kill instead of an error. This driver refuses an EOA past the end of the file
// (a file libhdf5 closed has its EOA at its end), refuses reads past the end, and does not offer the
// metadata accumulator. libhdf5 then stops at the first impossible size with an error.
#include <hdf5.h>

namespace leo::eventcam {

// A file-access property list selecting the driver (close it with H5Pclose); negative on failure.
hid_t hdf5AccessWithinFileBounds();

}  // namespace leo::eventcam
