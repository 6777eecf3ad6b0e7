#pragma once
// The figures of a run folder (plots/):
//   saturation.png        APS saturated-pixel % over time, whole frame and mock-up (the paper's Fig. 2)
//   detection.png         centre error per event window over RoI saturation % (the paper's Fig. 6)
//   centre_error.png      the centre error alone
//   event_frames.avi      an animation of event frames (ON white, OFF blue) with the detected
//                         ellipse (green) and the ground-truth ellipse (red), MJPEG
#include <filesystem>
#include <optional>

#include "leo/eventcam/event.h"
#include "leo/sim/truth/evaluation.h"
#include "leo/sim/run/saturation_csv.h"

namespace leo::sim {

void plotSaturation(const std::filesystem::path& png, const std::vector<SaturationRow>& rows);
void plotDetectionAndSaturation(const std::filesystem::path& png, const Evaluation* evaluation, const std::vector<SaturationRow>& rows);

struct AnimationOptions {
  double frame_interval_s = 0.01;  // events accumulated per animation frame
  double playback_fps = 25.0;
};
// Returns false (and writes nothing) when OpenCV cannot encode MJPEG here.
bool writeEventAnimation(const std::filesystem::path& avi, const eventcam::EventStream& events, int width, int height,
                         const std::vector<detect::WindowDetection>* detections, const std::vector<LabelRow>& labels,
                         const AnimationOptions& o);

}  // namespace leo::sim
