// A frames folder's timestamps.csv.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "leo/core/error.h"
#include "leo/eventcam/io/frame_sequence.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  leo::fuzz::writeInput("timestamps.csv", data, size);
  try {
    leo::eventcam::readFrameIndex(leo::fuzz::scratchDir());
  } catch (const leo::InputError&) {
  }
  return 0;
}
