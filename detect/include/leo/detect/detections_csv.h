#pragma once
// detections.csv: one row per event window, the same bytes for the same events and settings.
//   window, t_start_s, t_end_s, found, ellipse_cx_px, ellipse_cy_px, ellipse_a_px, ellipse_b_px,
//   ellipse_angle_deg, inliers, skeleton_px, centre_u_px, centre_v_px (image of the recovered 3D
//   centre), tx_m, ty_m, tz_m, nx, ny, nz (chosen pose, camera frame), alt_tx_m, alt_ty_m, alt_tz_m,
//   alt_nx, alt_ny, alt_nz (the other circle solution), support, ring_x_x, ring_x_y, ring_x_z,
//   marker_contrast, tracked, tracked_tx_m .. tracked_nz (the temporal filter's pose).
// The stage timings, wall clock, go to NAME_timing.csv beside it:
//   window, histogram_ms, filter_ms, skeleton_ms, ransac_ms, refine_ms, pose_ms, total_ms
// Files of earlier builds (timings inline, fewer columns) still read.
#include <filesystem>
#include <vector>

#include "leo/detect/pipeline.h"

namespace leo::detect {

void writeDetectionsCsv(const std::filesystem::path& path, const std::vector<WindowDetection>& detections);
void writeDetectionTimingCsv(const std::filesystem::path& path, const std::vector<WindowDetection>& detections);
std::filesystem::path detectionTimingPathFor(const std::filesystem::path& detections_csv);  // NAME_timing.csv
std::vector<WindowDetection> readDetectionsCsv(const std::filesystem::path& path);          // InputError with file:line

}  // namespace leo::detect
