#pragma once
// `leosim events`: frames from any source (eventcam/io/frame_source.h) through a scenario's lens and
// DAVIS-346 into events, and APS frames when asked. Decoding a frame is most of the cost and the
// emulator must see frames in order, so a TBB pipeline reads ahead a bounded number of frames,
// decodes and applies the lens to them in parallel, and feeds the emulator serially; events are the
// same whatever the thread count.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <vector>

#include "leo/eventcam/dvs.h"
#include "leo/eventcam/event.h"
#include "leo/eventcam/io/frame_source.h"
#include "leo/sim/run/saturation_csv.h"
#include "leo/sim/config/scenario.h"

namespace leo::sim {

struct FramesToEventsOptions {
  std::filesystem::path aps_out;  // empty: no APS frames; else NNNNNN.png/.exr and saturation rows
  int threads = 0;                // 0: all cores
  // Frames decoded ahead of the emulator, per thread: bounds memory (a frame is 0.36 MB, 1.4 with colour).
  int read_ahead_per_thread = 4;
  std::function<void()> on_frame;  // after each frame reaches the emulator (progress)
};

struct FramesToEventsResult {
  eventcam::EventStream events;
  std::vector<SaturationRow> saturation;
  std::size_t frames = 0;
  double first_t_s = 0.0, last_t_s = 0.0;
};

// The frame source's size must be the scenario camera's; its `colour` must be set for colour APS.
FramesToEventsResult framesToEvents(eventcam::FrameSource& source, const Scenario& scenario, const eventcam::DvsOptions& dvs,
                                    const FramesToEventsOptions& options);

}  // namespace leo::sim
