#include "leo/detect/detections_csv.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "leo/core/atomic_file.h"
#include "leo/core/csv_row.h"
#include "leo/core/error.h"
#include "leo/core/time.h"

namespace leo::detect {
namespace {
const char* const kHeader =
    "window,t_start_s,t_end_s,found,ellipse_cx_px,ellipse_cy_px,ellipse_a_px,ellipse_b_px,ellipse_angle_deg,inliers,skeleton_px,"
    "centre_u_px,centre_v_px,tx_m,ty_m,tz_m,nx,ny,nz,alt_tx_m,alt_ty_m,alt_tz_m,alt_nx,alt_ny,alt_nz,"
    "histogram_ms,filter_ms,skeleton_ms,ransac_ms,pose_ms,total_ms";
constexpr size_t kLegacyColumns = 31;
// Added in session 4 after the legacy columns, so older files still read.
const char* const kRefineColumns = ",refine_ms,support";
constexpr size_t kRefineColumnCount = 33;
// Added with the markers (NaN where they were not found).
const char* const kMarkerColumns = ",ring_x_x,ring_x_y,ring_x_z,marker_contrast";
constexpr size_t kMarkerColumnCount = 37;
// Added with the temporal filter: whether a track exists at the window (1: taken from this window's
// detection, 2: predicted only, 0: none) and its pose.
const char* const kTrackColumns = ",tracked,tracked_tx_m,tracked_ty_m,tracked_tz_m,tracked_nx,tracked_ny,tracked_nz";
constexpr size_t kColumns = 44;
}  // namespace

void writeDetectionsCsv(const std::filesystem::path& path, const std::vector<WindowDetection>& detections) {
  std::ostringstream out;
  out << kHeader << kRefineColumns << kMarkerColumns << kTrackColumns << '\n';
  for (size_t i = 0; i < detections.size(); ++i) {
    const WindowDetection& d = detections[i];
    const auto& e = d.ellipse;
    const auto& p = d.pose;
    const auto& q = d.alternative;
    const auto& t = d.timing;
    out << fmt::format("{},{:.9f},{:.9f},{:d},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
                       "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
                       i, nsToSeconds(d.window.t_start_ns), nsToSeconds(d.window.t_end_ns), d.found, e.centre_px.x(),
                       e.centre_px.y(), e.semi_major_px, e.semi_minor_px, e.angle_rad * 180.0 / M_PI, d.inliers, d.skeleton_pixels, p.centre_px.x(),
                       p.centre_px.y(), p.centre_cam.x(), p.centre_cam.y(), p.centre_cam.z(), p.normal_cam.x(), p.normal_cam.y(), p.normal_cam.z(),
                       q.centre_cam.x(), q.centre_cam.y(), q.centre_cam.z(), q.normal_cam.x(), q.normal_cam.y(), q.normal_cam.z(), t.histogram_ms,
                       t.filter_ms, t.skeleton_ms, t.ransac_ms, t.pose_ms, t.total_ms, t.refine_ms, d.support, d.ring_x_cam.x(), d.ring_x_cam.y(),
                       d.ring_x_cam.z(), d.marker_contrast, d.tracked.valid ? (d.tracked.measured ? 1 : 2) : 0, d.tracked.centre_cam.x(),
                       d.tracked.centre_cam.y(), d.tracked.centre_cam.z(), d.tracked.normal_cam.x(), d.tracked.normal_cam.y(), d.tracked.normal_cam.z());
  }
  writeFileAtomically(path, out.str());
}

std::vector<WindowDetection> readDetectionsCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open detections file");
  std::string line;
  const std::string with_refine = std::string(kHeader) + kRefineColumns, with_markers = with_refine + kMarkerColumns, with_track = with_markers + kTrackColumns;
  if (!std::getline(in, line) || (line != kHeader && line != with_refine && line != with_markers && line != with_track))
    throw InputError(path.string() + ":1: expected the detections.csv header");
  const size_t columns = line == kHeader ? kLegacyColumns : line == with_refine ? kRefineColumnCount : line == with_markers ? kMarkerColumnCount : kColumns;
  std::vector<WindowDetection> out;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const std::vector<double> v = parseNumericCsvRow(path.string(), line_no, line, columns);
    WindowDetection d;
    d.window.t_start_ns = std::llround(v[1] * kNsPerSecond);
    d.window.t_end_ns = std::llround(v[2] * kNsPerSecond);
    d.found = v[3] != 0.0;
    d.ellipse.centre_px = {v[4], v[5]};
    d.ellipse.semi_major_px = v[6], d.ellipse.semi_minor_px = v[7], d.ellipse.angle_rad = v[8] * M_PI / 180.0;
    d.inliers = static_cast<int>(v[9]), d.skeleton_pixels = static_cast<int>(v[10]);
    d.pose.centre_px = {v[11], v[12]};
    d.pose.centre_cam = {v[13], v[14], v[15]};
    d.pose.normal_cam = {v[16], v[17], v[18]};
    d.alternative.centre_cam = {v[19], v[20], v[21]};
    d.alternative.normal_cam = {v[22], v[23], v[24]};
    d.timing.histogram_ms = v[25], d.timing.filter_ms = v[26], d.timing.skeleton_ms = v[27];
    d.timing.ransac_ms = v[28], d.timing.pose_ms = v[29], d.timing.total_ms = v[30];
    if (columns >= kRefineColumnCount) d.timing.refine_ms = v[31], d.support = v[32];
    if (columns >= kMarkerColumnCount) d.ring_x_cam = {v[33], v[34], v[35]}, d.marker_contrast = v[36];
    if (columns >= kColumns) {
      d.tracked.valid = v[37] != 0.0, d.tracked.measured = v[37] == 1.0;
      d.tracked.centre_cam = {v[38], v[39], v[40]};
      d.tracked.normal_cam = {v[41], v[42], v[43]};
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace leo::detect
