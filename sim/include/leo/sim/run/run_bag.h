#pragma once
// A run as the bench records it: `events.bag` with the DAVIS's events, APS frames and calibration,
// the UR5e's joint states and transforms at every render time, and the ring's ground truth
// (eventcam/io/bench_bag.h has the topics and types; docs/outputs.md the layout).
#include <filesystem>
#include <vector>

#include "leo/eventcam/event.h"
#include "leo/render/camera_model.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/run/run_options.h"
#include "leo/sim/run/saturation_csv.h"
#include "leo/sim/truth/labels_csv.h"

namespace leo::sim {

// The APS frames are read back from out/aps/ (as the run wrote them), one per saturation row.
void writeRunBag(const std::filesystem::path& bag, const Scenario& s, const BagFrameNames& frames, const eventcam::EventStream& events,
                 const std::vector<LabelRow>& labels, const std::vector<SaturationRow>& saturation, const std::filesystem::path& aps_dir,
                 const render::CameraModel& camera);

}  // namespace leo::sim
