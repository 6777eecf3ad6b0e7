// labels.csv, the ground truth leosim eval reads.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "leo/core/error.h"
#include "leo/sim/truth/labels_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    leo::sim::readLabelsCsv(leo::fuzz::writeInput("labels.csv", data, size));
  } catch (const leo::InputError&) {
  }
  return 0;
}
