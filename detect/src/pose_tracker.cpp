#include "leo/detect/pose_tracker.h"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <cmath>

#include "leo/core/error.h"
#include "leo/core/time.h"
#include "leo/core/angle.h"

namespace leo::detect {

void PoseTrackerOptions::check() const {
  if (!(gate_position_m > 0.0)) throw OptionError("gate_position_m", "a distance > 0 m", fmt::format("{}", gate_position_m));
  if (max_coast_windows < 0) throw OptionError("max_coast_windows", "an integer >= 0", std::to_string(max_coast_windows));
  for (const auto& [name, gain] : {std::pair{"position_gain", position_gain},
                                   {"velocity_gain", velocity_gain},
                                   {"normal_gain", normal_gain},
                                   {"roll_gain", roll_gain}})
    if (!(gain > 0.0 && gain <= 1.0)) throw OptionError(name, "a gain in (0, 1]", fmt::format("{}", gain));
}

namespace {

double midSeconds(const EventWindow& w) { return 0.5 * nsToSeconds(w.t_start_ns + w.t_end_ns); }

// `x` turned about `n` by the signed angle from x to `towards` (both laid into the plane normal to n),
// folded into (-symmetry/2, symmetry/2] and scaled by gain.
Eigen::Vector3d turnTowards(const Eigen::Vector3d& x, const Eigen::Vector3d& towards, const Eigen::Vector3d& n, double gain,
                            double symmetry_rad) {
  const Eigen::Vector3d a = (x - n * n.dot(x)).normalized(), b = towards - n * n.dot(towards);
  if (b.squaredNorm() < 1e-12 || !a.allFinite()) return a;
  const double angle = std::remainder(std::atan2(a.cross(b).dot(n), a.dot(b)), symmetry_rad);
  return Eigen::AngleAxisd(gain * angle, n) * a;
}

}  // namespace

std::vector<TrackedPose> trackPoses(const std::vector<WindowDetection>& detections, const PoseTrackerOptions& o, double roll_symmetry_deg) {
  o.check();
  const double symmetry = radiansFromDegrees(roll_symmetry_deg);
  std::vector<TrackedPose> out;
  TrackedPose track;
  double t_last = 0.0;
  int coasted = 0;
  for (const WindowDetection& d : detections) {
    const double t = midSeconds(d.window);
    TrackedPose predicted = track;
    if (track.valid) predicted.centre_cam += track.velocity_m_s * (t - t_last);
    predicted.measured = false;
    const bool in_gate = d.found && (!track.valid || (d.pose.centre_cam - predicted.centre_cam).norm() <= o.gate_position_m);
    if (in_gate) {
      // The markers' choice of circle pose stands; otherwise the one continuing the track.
      const bool markers = std::isfinite(d.marker_contrast);
      const CirclePose& z =
          markers || !track.valid || d.pose.normal_cam.dot(track.normal_cam) >= d.alternative.normal_cam.dot(track.normal_cam)
              ? d.pose
              : d.alternative;
      if (!track.valid) {
        track = TrackedPose{true, true, z.centre_cam, Eigen::Vector3d::Zero(), z.normal_cam.normalized(), d.ring_x_cam};
      } else {
        const double dt = std::max(1e-6, t - t_last);
        const Eigen::Vector3d r = z.centre_cam - predicted.centre_cam;
        track.centre_cam = predicted.centre_cam + o.position_gain * r;
        track.velocity_m_s += (o.velocity_gain / dt) * r;
        track.normal_cam = (track.normal_cam + o.normal_gain * (z.normal_cam.normalized() - track.normal_cam)).normalized();
        if (d.ring_x_cam.allFinite())
          track.ring_x_cam = track.ring_x_cam.allFinite()
                                 ? turnTowards(track.ring_x_cam, d.ring_x_cam, track.normal_cam, o.roll_gain, symmetry)
                                 : d.ring_x_cam;
        else if (track.ring_x_cam.allFinite())
          track.ring_x_cam = (track.ring_x_cam - track.normal_cam * track.normal_cam.dot(track.ring_x_cam)).normalized();
        track.measured = true;
      }
      t_last = t;
      coasted = 0;
      out.push_back(track);
      continue;
    }
    if (track.valid && ++coasted > o.max_coast_windows) {
      track = TrackedPose{};
      out.push_back(track);
      continue;
    }
    out.push_back(predicted);
  }
  return out;
}

}  // namespace leo::detect
