#pragma once
// How far a render quality's events and sensor input are from a reference quality's, on the same
// window of the same scenario: the numbers `leosim study convergence` tabulates. Pure functions of
// events and frames, so they are tested on data made to have known answers.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "leo/eventcam/event.h"

namespace leo::sim {

struct EventCountStats {
  std::size_t events = 0, on = 0, pixels_with_events = 0;
  double onShare() const { return events ? static_cast<double>(on) / static_cast<double>(events) : 0.0; }
};
EventCountStats eventCountStats(const eventcam::EventStream& events, int width, int height);

// Events per pixel (both polarities), summed over block × block tiles (1: per pixel; edge tiles
// are partial).
std::vector<double> eventCountsPerTile(const eventcam::EventStream& events, int width, int height, int block);
// The same per tile and per time bin of bin_ns from start_ns: where and when (events outside
// [start_ns, start_ns + bins · bin_ns) are left out).
std::vector<double> eventCountsPerTileAndBin(const eventcam::EventStream& events, int width, int height, int block, std::int64_t start_ns,
                                             std::int64_t bin_ns, int bins);

// Pearson correlation; 0 when either side has no variance.
double pearsonCorrelation(const std::vector<double>& a, const std::vector<double>& b);

// The error of a frame sequence's log sensor input, ln(E + E_dark), against the reference's at the
// same times: over all pixels and frames its RMS and 99th percentile of |error|, and of its change
// from one frame to the next (what the DVS turns into events) the RMS and the share of pixel-frames
// where it passes `change_limit` (half a threshold, say: noise alone takes the pixel half-way to an
// event). A frozen error that never changes makes no events; a flickering one does.
struct LogInputError {
  double rms = 0.0, p99 = 0.0;
  double change_rms = 0.0, change_over_limit = 0.0;
};
LogInputError logInputError(const std::vector<std::vector<float>>& lux, const std::vector<std::vector<float>>& reference_lux,
                            double dark_lux, double change_limit);

}  // namespace leo::sim
