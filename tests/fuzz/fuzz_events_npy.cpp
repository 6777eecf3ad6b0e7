// The .npy event reader, through readEvents as leosim detect calls it.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "leo/core/error.h"
#include "leo/eventcam/io/event_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    leo::eventcam::readEvents(leo::fuzz::writeInput("events.npy", data, size));
  } catch (const leo::InputError&) {
  }
  return 0;
}
