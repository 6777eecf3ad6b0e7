#pragma once
// A temporal filter over the windows' ring poses: constant velocity for the centre (an alpha-beta
// filter), the normal and the roll smoothed towards each new measurement. A detection whose centre
// falls outside the gate around the prediction is not taken (a glint's ellipse cannot pull the track
// away); without a marker-chosen pose, the circle pose whose normal continues the track is taken;
// after max_coast_windows windows with nothing taken the track is dropped and the next detection
// starts a new one.
#include <vector>

#include "leo/detect/pipeline.h"
#include "leo/detect/pose_tracker_options.h"

namespace leo::detect {

// The filtered pose of every window, in order (valid false before the first detection and after a
// dropped track). roll_symmetry_deg: the markers' (120° for three equal ones).
std::vector<TrackedPose> trackPoses(const std::vector<WindowDetection>& detections, const PoseTrackerOptions& options,
                                    double roll_symmetry_deg);

}  // namespace leo::detect
