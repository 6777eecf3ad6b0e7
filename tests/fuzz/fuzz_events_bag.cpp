// The ROS bag event reader (ROS's bag library, in its reading child), through readEvents as leosim detect calls it.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "leo/core/error.h"
#include "leo/eventcam/io/event_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    leo::eventcam::readEvents(leo::fuzz::writeInput("events.bag", data, size));
  } catch (const leo::InputError&) {
  }
  return 0;
}
