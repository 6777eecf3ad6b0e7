// The event readers' coverage counters (clang's inline 8-bit counters, one section per module), for
// the .h5 target: its server process counts there, and the target adds what it counted to its own
// copy, which libFuzzer reads.
#include <cstdint>

extern "C" {
extern __attribute__((weak, visibility("hidden"))) std::uint8_t __start___sancov_cntrs[];
extern __attribute__((weak, visibility("hidden"))) std::uint8_t __stop___sancov_cntrs[];

__attribute__((visibility("default"))) void leoFuzzEventReaderCounters(std::uint8_t** begin, std::uint8_t** end) {
  *begin = __start___sancov_cntrs;
  *end = __stop___sancov_cntrs;
}
}
