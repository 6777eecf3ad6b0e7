#pragma once
// detections.csv: one row per event window.
//   window, t_start_s, t_end_s, found, ellipse_cx_px, ellipse_cy_px, ellipse_a_px, ellipse_b_px,
//   ellipse_angle_deg, inliers, skeleton_px, centre_u_px, centre_v_px (image of the recovered 3D
//   centre), tx_m, ty_m, tz_m, nx, ny, nz (chosen pose, camera frame), alt_tx_m, alt_ty_m, alt_tz_m,
//   alt_nx, alt_ny, alt_nz (the other circle solution), histogram_ms, filter_ms, skeleton_ms,
//   ransac_ms, pose_ms, total_ms
#include <filesystem>
#include <vector>

#include "leo/detect/pipeline.h"

namespace leo::detect {

void writeDetectionsCsv(const std::filesystem::path& path, const std::vector<WindowDetection>& detections);
std::vector<WindowDetection> readDetectionsCsv(const std::filesystem::path& path);  // InputError with file:line

}  // namespace leo::detect
