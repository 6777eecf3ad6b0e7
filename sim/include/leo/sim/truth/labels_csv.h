#pragma once
// labels.csv: the ground truth per time sample. One header line, then one row per time:
//   t_s, visible, in_front, facing, fraction_in_image,
//   tx_m, ty_m, tz_m, qw, qx, qy, qz            (cam_from_ring)
//   ellipse_valid, ellipse_exact, ellipse_cx_px, ellipse_cy_px, ellipse_a_px, ellipse_b_px, ellipse_angle_deg,
//   centre_u_px, centre_v_px                    (projection of the ring's 3D centre)
// Numbers are written with 17 significant digits so a reader recovers them exactly.
#include <filesystem>
#include <vector>

#include "leo/sim/truth/ring_truth.h"

namespace leo::sim {

struct LabelRow {
  double t_s = 0.0;
  RingTruth truth;
};

void writeLabelsCsv(const std::filesystem::path& path, const std::vector<LabelRow>& rows);
// Throws InputError naming file:line and column on malformed input.
std::vector<LabelRow> readLabelsCsv(const std::filesystem::path& path);

}  // namespace leo::sim
