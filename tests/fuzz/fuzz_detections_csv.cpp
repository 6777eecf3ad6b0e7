// detections.csv, as leosim eval reads it.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "leo/core/error.h"
#include "leo/detect/detections_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    leo::detect::readDetectionsCsv(leo::fuzz::writeInput("detections.csv", data, size));
  } catch (const leo::InputError&) {
  }
  return 0;
}
