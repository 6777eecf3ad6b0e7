#include "leo/sim/truth/labels_csv.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "leo/core/atomic_file.h"
#include "leo/core/csv_row.h"
#include "leo/core/error.h"
#include "leo/core/angle.h"

namespace leo::sim {
namespace {

const char* const kHeader =
    "t_s,visible,in_front,facing,fraction_in_image,tx_m,ty_m,tz_m,qw,qx,qy,qz,"
    "ellipse_valid,ellipse_exact,ellipse_cx_px,ellipse_cy_px,ellipse_a_px,ellipse_b_px,ellipse_angle_deg,"
    "centre_u_px,centre_v_px";
constexpr int kColumns = 21;

}  // namespace

void writeLabelsCsv(const std::filesystem::path& path, const std::vector<LabelRow>& rows) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << kHeader << '\n';
    for (const auto& r : rows) {
      const RingTruth& g = r.truth;
      const Eigen::Vector3d t = g.cam_from_ring.translation();
      const Eigen::Quaterniond q(g.cam_from_ring.linear());
      const auto& e = g.ellipse;
      out << fmt::format(
          "{:.17g},{:d},{:d},{:d},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
          "{:d},{:d},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
          r.t_s, g.visible, g.in_front, g.facing, g.fraction_in_image, t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z(), g.ellipse_valid,
          g.ellipse_exact, e.centre_px.x(), e.centre_px.y(), e.semi_major_px, e.semi_minor_px, degreesFromRadians(e.angle_rad),
          g.centre_px.x(), g.centre_px.y());
    }
  });
}

std::vector<LabelRow> readLabelsCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open labels file");
  std::string line;
  if (!std::getline(in, line) || line != kHeader)
    throw InputError(path.string() + ":1: expected the labels.csv header '" + std::string(kHeader).substr(0, 40) + "...'");
  std::vector<LabelRow> rows;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const std::vector<double> v = parseNumericCsvRow(path.string(), line_no, line, kColumns);
    LabelRow r;
    // A NaN time would be "nearest" to nothing and everything: every window would take its truth.
    if (!std::isfinite(v[0]))
      throw InputError(fmt::format("{}:{}: column 1 (t_s): expected a finite time in seconds, got {}", path.string(), line_no, v[0]));
    r.t_s = v[0];
    RingTruth& g = r.truth;
    g.visible = v[1] != 0.0, g.in_front = v[2] != 0.0, g.facing = v[3] != 0.0;
    g.fraction_in_image = v[4];
    g.cam_from_ring = Eigen::Isometry3d::Identity();
    g.cam_from_ring.translation() = Eigen::Vector3d(v[5], v[6], v[7]);
    g.cam_from_ring.linear() = Eigen::Quaterniond(v[8], v[9], v[10], v[11]).normalized().toRotationMatrix();
    g.ellipse_valid = v[12] != 0.0, g.ellipse_exact = v[13] != 0.0;
    g.ellipse.centre_px = {v[14], v[15]};
    g.ellipse.semi_major_px = v[16], g.ellipse.semi_minor_px = v[17];
    g.ellipse.angle_rad = radiansFromDegrees(v[18]);
    g.centre_px = {v[19], v[20]};
    rows.push_back(r);
  }
  return rows;
}

}  // namespace leo::sim
