#include "leo/sim/run/run_bag.h"

#include <fmt/format.h>

#include "leo/core/angle.h"
#include "leo/core/time.h"
#include "leo/eventcam/io/aps_files.h"
#include "leo/eventcam/io/bench_bag.h"
#include "leo/sim/robot/ur5e.h"

namespace leo::sim {
namespace fs = std::filesystem;
namespace {

eventcam::BagPose bagPose(const Eigen::Isometry3d& parent_from_child) {
  const Eigen::Vector3d p = parent_from_child.translation();
  const Eigen::Quaterniond q(parent_from_child.linear());
  return {{p.x(), p.y(), p.z()}, {q.w(), q.x(), q.y(), q.z()}};
}

eventcam::BagCameraInfo cameraInfo(const render::CameraModel& camera, const render::Distortion& d) {
  eventcam::BagCameraInfo info;
  info.width = camera.width(), info.height = camera.height();
  const Eigen::Matrix3d K = camera.K();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) info.K[static_cast<size_t>(3 * r + c)] = K(r, c);
  info.plumb_bob = {d.k1, d.k2, d.p1, d.p2, d.k3};
  return info;
}

// base -> tool0 -> mock-up -> ring and the camera, all under the world, at joints q.
std::vector<eventcam::BagTransform> benchTransforms(const BenchGeometry& bench, const Joints& q, const BagFrameNames& f) {
  return {{f.world, f.base, bagPose(bench.world_from_base)},
          {f.base, f.tool, bagPose(Ur5e::baseFromFlange(q))},
          {f.tool, f.mockup, bagPose(bench.flange_from_mockup)},
          {f.mockup, f.ring, bagPose(bench.mockup_from_ring)},
          {f.world, f.camera, bagPose(bench.world_from_cam)}};
}

eventcam::BagRingTruth ringTruth(const RingTruth& t) {
  eventcam::BagRingTruth b;
  b.visible = t.visible, b.in_front = t.in_front, b.cam_from_ring = bagPose(t.cam_from_ring);
  b.ellipse_valid = t.ellipse_valid, b.ellipse_exact = t.ellipse_exact;
  if (t.ellipse_valid) {
    b.ellipse_cx_px = t.ellipse.centre_px.x(), b.ellipse_cy_px = t.ellipse.centre_px.y();
    b.ellipse_a_px = t.ellipse.semi_major_px, b.ellipse_b_px = t.ellipse.semi_minor_px;
    b.ellipse_angle_deg = degreesFromRadians(t.ellipse.angle_rad);
  }
  b.centre_u_px = t.centre_px.x(), b.centre_v_px = t.centre_px.y();
  return b;
}

}  // namespace

void writeRunBag(const fs::path& bag_path, const Scenario& s, const BagFrameNames& frames, const eventcam::EventStream& events,
                 const std::vector<LabelRow>& labels, const std::vector<SaturationRow>& saturation, const fs::path& aps_dir,
                 const render::CameraModel& camera) {
  eventcam::BenchBagWriter bag(bag_path, frames.camera);
  bag.events(events, {camera.width(), camera.height()});
  const eventcam::BagCameraInfo info = cameraInfo(camera, s.bench.camera.distortion);
  // The driver publishes the calibration with every APS frame; a run without frames gets it once.
  if (saturation.empty()) bag.cameraInfo(labels.empty() ? 0 : secondsToNs(labels.front().t_s), info);
  for (const SaturationRow& row : saturation) {
    eventcam::ApsFrame frame = eventcam::readApsPng(aps_dir / fmt::format("{:06d}.png", row.frame), s.aps.adc_bits);
    frame.index = row.frame;
    frame.t_start_ns = secondsToNs(row.t_start_s), frame.t_end_ns = secondsToNs(row.t_end_s);
    bag.apsFrame(frame, s.aps.adc_bits);
    bag.cameraInfo(frame.t_end_ns, info);
  }
  // The joints as the UR ROS driver names them on /joint_states, in the kinematic chain's order.
  const std::vector<std::string> joint_names = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                                "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  for (const LabelRow& label : labels) {
    const std::int64_t t_ns = secondsToNs(label.t_s);
    const Joints q = s.jointsAt(label.t_s);
    bag.jointStates(t_ns, joint_names, std::vector<double>(q.data(), q.data() + q.size()));
    bag.transforms(t_ns, benchTransforms(s.bench, q, frames));
    bag.groundTruth(t_ns, ringTruth(label.truth));
  }
  bag.close();
}

}  // namespace leo::sim
