// YAML → Scenario. Each section's keys, defaults and units are documented in configs/README.md.
#include <cmath>

#include "leo/sim/config/config_reader.h"
#include "leo/sim/scenario.h"

namespace leo::sim {
namespace {
constexpr double kRad = M_PI / 180.0;

render::CameraIntrinsics readCamera(ConfigReader r) {
  const auto presets = render::lensPresetNames();
  render::CameraIntrinsics c = render::davis346WithLens(r.choice("lens", "4.5mm", presets));
  c.width_px = r.integer("width_px", c.width_px);
  c.height_px = r.integer("height_px", c.height_px);
  c.pixel_pitch_m = r.number("pixel_pitch_um", c.pixel_pitch_m * 1e6) * 1e-6;
  c.focal_length_mm = r.number("focal_length_mm", c.focal_length_mm);
  c.f_number = r.number("f_number", c.f_number);
  if (r.has("principal_point_px")) c.principal_point_px = r.vector<2>("principal_point_px", Eigen::Vector2d::Zero());
  ConfigReader d = r.section("distortion");
  c.distortion = {d.number("k1", 0.0), d.number("k2", 0.0), d.number("k3", 0.0), d.number("p1", 0.0), d.number("p2", 0.0)};
  r.check(c);
  return c;
}

Ur5eLimits readLimits(ConfigReader r) {
  Ur5eLimits l;
  l.position_rad = r.number("position_deg", l.position_rad / kRad) * kRad;
  l.speed_rad_s = r.number("speed_deg_s", l.speed_rad_s / kRad) * kRad;
  l.acceleration_rad_s2 = r.number("acceleration_deg_s2", l.acceleration_rad_s2 / kRad) * kRad;
  r.check(l);
  return l;
}

DockingPortGeometry readPort(ConfigReader r) {
  DockingPortGeometry p;
  p.ring_radius_m = r.number("ring_radius_m", p.ring_radius_m);
  p.ring_width_m = r.number("ring_width_m", p.ring_width_m);
  p.marker_length_m = r.number("marker_length_m", p.marker_length_m);
  p.marker_width_m = r.number("marker_width_m", p.marker_width_m);
  p.marker_radius_m = r.number("marker_radius_m", p.marker_radius_m);
  const Eigen::Vector3d angles = r.vector<3>("marker_angles_deg", {p.marker_angles_deg[0], p.marker_angles_deg[1], p.marker_angles_deg[2]});
  p.marker_angles_deg = {angles[0], angles[1], angles[2]};
  r.check(p);
  return p;
}

Joints readJointsDeg(ConfigReader& r, const std::string& key, const Joints& fallback) {
  return r.vector<6>(key, fallback / kRad) * kRad;
}

PoseTarget readPoseTarget(ConfigReader r, PoseTarget::Frame frame, PoseTarget::Body body) {
  PoseTarget p{frame, body, Eigen::Isometry3d::Identity()};
  Eigen::Isometry3d fallback = Eigen::Isometry3d::Identity();
  // A ring or mock-up placed in the camera frame faces the camera unless told otherwise.
  if (frame == PoseTarget::Frame::kCamera) fallback.linear() = ringFacingCamera();
  if (!r.has("translation_m")) r.fail("translation_m", "a list of 3 numbers");
  p.pose = readTransform(r, fallback);
  return p;
}

TrajectorySpec readWaypoints(ConfigReader& r) {
  TrajectorySpec spec;
  const auto items = r.sectionList("waypoints");
  if (items.empty()) r.fail("waypoints", "a list of at least one waypoint");
  static const std::vector<std::pair<std::string, std::pair<PoseTarget::Frame, PoseTarget::Body>>> pose_keys{
      {"ring_in_camera", {PoseTarget::Frame::kCamera, PoseTarget::Body::kRing}},
      {"mockup_in_camera", {PoseTarget::Frame::kCamera, PoseTarget::Body::kMockup}},
      {"ring_in_world", {PoseTarget::Frame::kWorld, PoseTarget::Body::kRing}},
      {"mockup_in_world", {PoseTarget::Frame::kWorld, PoseTarget::Body::kMockup}}};
  for (size_t i = 0; i < items.size(); ++i) {
    ConfigReader w = items[i];
    TrajectoryWaypointSpec spec_w;
    spec_w.label = "waypoints[" + std::to_string(i) + "]";
    int given = w.has("joints_deg") ? 1 : 0;
    if (w.has("joints_deg")) spec_w.joints = readJointsDeg(w, "joints_deg", Joints::Zero());
    for (const auto& [key, kind] : pose_keys) {
      if (!w.has(key)) continue;
      ++given;
      spec_w.pose = readPoseTarget(w.section(key), kind.first, kind.second);
    }
    if (given != 1)
      w.fail("joints_deg", "exactly one of joints_deg, ring_in_camera, mockup_in_camera, ring_in_world, mockup_in_world");
    if (w.has("time_s")) spec_w.time_s = w.number("time_s", 0.0);
    spec_w.pause_s = w.number("pause_s", 0.0);
    if (spec_w.pause_s < 0.0) w.fail("pause_s", "a number >= 0");
    spec.waypoints.push_back(spec_w);
  }
  return spec;
}

TrajectorySpec readGenerator(ConfigReader& r, const std::string& generator) {
  ConfigReader g = r.section(generator);
  TrajectorySpec spec;
  try {
    if (generator == "approach") {
      ApproachOptions o;
      o.from_range_m = g.number("from_range_m", o.from_range_m);
      o.to_range_m = g.number("to_range_m", o.to_range_m);
      o.duration_s = g.number("duration_s", o.duration_s);
      o.yaw_deg = g.number("yaw_deg", o.yaw_deg);
      o.tilt_deg = g.number("tilt_deg", o.tilt_deg);
      o.offset_m = g.vector<2>("offset_m", o.offset_m);
      o.steps = g.integer("steps", o.steps);
      g.check(o);
      spec = generateApproach(o);
    } else if (generator == "fly_around") {
      FlyAroundOptions o;
      o.range_m = g.number("range_m", o.range_m);
      o.from_deg = g.number("from_deg", o.from_deg);
      o.to_deg = g.number("to_deg", o.to_deg);
      o.tilt_deg = g.number("tilt_deg", o.tilt_deg);
      o.duration_s = g.number("duration_s", o.duration_s);
      o.steps = g.integer("steps", o.steps);
      g.check(o);
      spec = generateFlyAround(o);
    } else if (generator == "tilt_sweep") {
      TiltSweepOptions o;
      o.range_m = g.number("range_m", o.range_m);
      o.amplitude_deg = g.number("amplitude_deg", o.amplitude_deg);
      o.cycles = g.number("cycles", o.cycles);
      o.yaw_deg = g.number("yaw_deg", o.yaw_deg);
      o.duration_s = g.number("duration_s", o.duration_s);
      o.steps = g.integer("steps", o.steps);
      g.check(o);
      spec = generateTiltSweep(o);
    } else if (generator == "slow_drift") {
      SlowDriftOptions o;
      o.range_m = g.number("range_m", o.range_m);
      o.speed_m_s = g.number("speed_mm_s", o.speed_m_s * 1e3) * 1e-3;
      o.duration_s = g.number("duration_s", o.duration_s);
      o.yaw_deg = g.number("yaw_deg", o.yaw_deg);
      o.tilt_deg = g.number("tilt_deg", o.tilt_deg);
      o.direction_cam = g.vector<3>("direction_cam", o.direction_cam);
      o.steps = g.integer("steps", o.steps);
      g.check(o);
      spec = generateSlowDrift(o);
    } else {  // random
      RandomTrajectoryOptions o;
      o.seed = g.unsignedInteger("seed", o.seed);
      o.box_min_cam_m = g.vector<3>("box_min_cam_m", o.box_min_cam_m);
      o.box_max_cam_m = g.vector<3>("box_max_cam_m", o.box_max_cam_m);
      o.max_yaw_deg = g.number("max_yaw_deg", o.max_yaw_deg);
      o.max_tilt_deg = g.number("max_tilt_deg", o.max_tilt_deg);
      o.speed_m_s = g.number("speed_m_s", o.speed_m_s);
      o.angular_speed_deg_s = g.number("angular_speed_deg_s", o.angular_speed_deg_s);
      o.waypoints = g.integer("waypoints", o.waypoints);
      g.check(o);
      spec = generateRandom(o);
    }
  } catch (const OptionError& e) {
    g.failAtField(e.field(), e.expected(), e.got());
  }
  return spec;
}

}  // namespace

Eigen::Isometry3d Scenario::camFromRingAt(double t_s) const {
  return bench.camFromRing(trajectory ? trajectory->position(t_s) : bench.home_q);
}

Scenario::Twist Scenario::ringVelocityInCamera(double t_s) const {
  constexpr double h = 1e-4;  // trajectories are quintic in time: O(h²) error is ~1e-9 relative
  const Eigen::Isometry3d a = camFromRingAt(t_s - h), b = camFromRingAt(t_s + h);
  Twist v;
  v.linear_m_s = (b.translation() - a.translation()) / (2 * h);
  const Eigen::AngleAxisd delta(b.linear() * a.linear().transpose());
  v.angular_rad_s = delta.axis() * delta.angle() / (2 * h);
  return v;
}

Scenario loadScenario(const std::filesystem::path& file) {
  Scenario s;
  s.source_file = file;
  s.resolved = loadConfigFile(file);
  ConfigReader root(*s.resolved, "");
  s.name = root.string("name", file.stem().string());
  s.seed = root.unsignedInteger("seed", 1);

  ConfigReader camera = root.section("camera");
  s.bench.camera = readCamera(camera);
  ConfigReader cam_pose = camera.section("world_from_cam");
  s.bench.world_from_cam = readTransform(cam_pose, s.bench.world_from_cam);

  ConfigReader robot = root.section("robot");
  ConfigReader base_pose = robot.section("world_from_base");
  s.bench.world_from_base = readTransform(base_pose, s.bench.world_from_base);
  s.bench.limits = readLimits(robot.section("limits"));
  s.bench.home_q = readJointsDeg(robot, "home_joints_deg", s.bench.home_q);

  ConfigReader mockup = root.section("mockup");
  ConfigReader mount = mockup.section("flange_from_mockup");
  s.bench.flange_from_mockup = readTransform(mount, s.bench.flange_from_mockup);
  ConfigReader ring_pose = mockup.section("mockup_from_ring");
  s.bench.mockup_from_ring = readTransform(ring_pose, s.bench.mockup_from_ring);
  s.bench.port = readPort(mockup.section("port"));

  if (root.has("trajectory")) {
    ConfigReader tr = root.section("trajectory");
    TrajectorySpec spec;
    s.trajectory_kind = tr.choice("generator", "waypoints", {"waypoints", "approach", "fly_around", "tilt_sweep", "slow_drift", "random"});
    spec = s.trajectory_kind == "waypoints" ? readWaypoints(tr) : readGenerator(tr, s.trajectory_kind);
    spec.timing.speed_fraction = tr.number("speed_fraction", spec.timing.speed_fraction);
    tr.check(spec.timing);
    try {
      s.trajectory = buildTrajectory(spec, s.bench);
    } catch (const OptionError& e) {
      // Listed waypoints point at themselves; generated ones ("approach (pose 3 of 12)") at the
      // generator's section.
      const bool listed = e.field().rfind("waypoints[", 0) == 0;
      throw ConfigError(tr.whereOfField(listed ? e.field() : s.trajectory_kind),
                        "key '" + tr.keyPath(e.field()) + "': expected " + e.expected() + ", got " + e.got());
    }
  } else {
    s.trajectory_kind = "none";
  }
  rejectUnusedKeys(*s.resolved);
  return s;
}

}  // namespace leo::sim
