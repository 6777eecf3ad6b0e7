// The .h5 event reader, as readEventsHdf5's child runs it, in a server process this target keeps
// (library_fault_server.h): a fault in libhdf5 is what production turns into an InputError, one in
// leosim's reader a finding.
#include <dlfcn.h>

#include <cstring>

#include "fuzz_input_file.h"
#include "io/hdf5_events_in_process.h"
#include "library_fault_server.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  initialiseLibraryFaultServer();
  g_fault_server.target = "fuzz_events_h5";
  g_fault_server.isLibraryFrame = [](const Dl_info& frame) { return std::strstr(frame.dli_fname, "libhdf5") != nullptr; };
  g_fault_server.read = [](const std::filesystem::path& input) { leo::eventcam::readEventsHdf5InThisProcess(input, {0, 0}); };
  // A header whose chunks claim tens of MiB costs more than this before it is refused; at 0.1 s a
  // mutated campaign ran 55 inputs/s, at 0.02 s 46. The seeds take about 2 ms.
  g_fault_server.slow_input_cpu_s = 0.005;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return readInServer(leo::fuzz::writeInput("events.h5", data, size)) ? 0 : -1;  // -1: run, but kept out of the corpus
}
