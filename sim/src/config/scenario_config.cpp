// YAML → Scenario. Each section's keys, defaults and units are documented in configs/README.md.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "leo/render/color.h"
#include "leo/sim/config/augmentation_config.h"
#include "leo/sim/config/bench_config.h"
#include "leo/sim/config/config_reader.h"
#include "leo/sim/config/detection_config.h"
#include "leo/sim/config/lights_config.h"
#include "leo/sim/config/run_options_config.h"
#include "leo/sim/config/option_reader.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/config/sensor_config.h"
#include "leo/core/angle.h"

namespace leo::sim {
namespace {

render::CameraIntrinsics readCamera(ConfigReader r, std::string& lens) {
  lens = r.choice("lens", lens, render::lensPresetNames());
  render::CameraIntrinsics c = render::davis346WithLens(lens);
  readOptions(r, c);
  return c;
}

Joints readJointsDeg(ConfigReader& r, const std::string& key, const Joints& fallback) {
  return r.vector<6>(key, fallback / kRadiansPerDegree) * kRadiansPerDegree;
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
    if (given != 1) w.fail("joints_deg", "exactly one of joints_deg, ring_in_camera, mockup_in_camera, ring_in_world, mockup_in_world");
    if (w.has("time_s")) spec_w.time_s = w.requiredNumber("time_s");
    spec_w.pause_s = w.number("pause_s", spec_w.pause_s);
    if (spec_w.pause_s < 0.0) w.fail("pause_s", "a number >= 0");
    spec.waypoints.push_back(spec_w);
  }
  return spec;
}

TrajectorySpec readGenerator(ConfigReader& r, const std::string& generator, TrajectoryGenerators& options) {
  ConfigReader g = r.section(generator);
  TrajectorySpec spec;
  try {
    if (generator == "approach") {
      ApproachOptions& o = options.approach;
      readOptions(g, o);
      spec = generateApproach(o);
    } else if (generator == "fly_around") {
      FlyAroundOptions& o = options.fly_around;
      readOptions(g, o);
      spec = generateFlyAround(o);
    } else if (generator == "tilt_sweep") {
      TiltSweepOptions& o = options.tilt_sweep;
      readOptions(g, o);
      spec = generateTiltSweep(o);
    } else if (generator == "slow_drift") {
      SlowDriftOptions& o = options.slow_drift;
      readOptions(g, o);
      spec = generateSlowDrift(o);
    } else {  // random
      RandomTrajectoryOptions& o = options.random;
      readOptions(g, o);
      spec = generateRandom(o);
    }
  } catch (const OptionError& e) {
    g.failAtField(e.field(), e.expected(), e.got());
  }
  return spec;
}

}  // namespace

namespace {

// Lights: see configs/README.md.
render::Rgb readTint(ConfigReader& r, const render::Rgb& fallback) {
  if (r.has("tint_rgb") && r.has("cct_k")) r.fail("cct_k", "either tint_rgb or cct_k, not both");
  try {
    if (r.has("cct_k")) return render::blackbodyTint(r.requiredNumber("cct_k"));
    if (!r.has("tint_rgb")) return fallback;
    return render::unitLuminanceTint(r.requiredVector<3>("tint_rgb").array());
  } catch (const OptionError& e) {
    r.failAtField(e.field() == "cct_k" ? "cct_k" : "tint_rgb", e.expected(), e.got());
  }
}

// A rotation whose z axis points from `from` towards `to` (x kept horizontal where possible).
Eigen::Matrix3d aimZ(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d z = (to - from).normalized();
  const Eigen::Vector3d up = std::abs(z.z()) < 0.99 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x = up.cross(z).normalized();
  Eigen::Matrix3d r;
  r << x, z.cross(x), z;
  return r;
}

// Disabled lights are still read and checked, so a preset that switches one off neither hides its
// mistakes nor leaves its keys unread: each reader returns the light, and the caller keeps it where
// enabled. Brightness is kept as stated; render resolves it.
render::SunDesc readSun(ConfigReader& r, const Eigen::Vector3d& work_area_world, bool& enabled) {
  SunKeys keys;
  readOptions(r, keys);
  render::SunDesc s = keys.sun;
  s.direction_to_sun_world = keys.direction_to_sun_world;
  s.tint = readTint(r, s.tint);
  // render's sun takes 0 for a true sun at infinity, but the bench's room is closed: its light
  // would fall on the outside of the walls and the bench would render black.
  if (!(keys.aperture_radius_m > 0.0))
    r.fail("aperture_radius_m",
           "a lamp aperture > 0 in m (the bench room is closed: a true sun at infinity, 0, would light nothing inside it)");
  s.aperture_radius_m = keys.aperture_radius_m;
  s.aperture_distance_m = keys.distance_m;
  s.aperture_target = work_area_world;
  r.check(s);
  enabled = keys.enabled;
  return s;
}

// An Earthshine panel aimed at the work area. An illuminance_lux is what it gives on a probe at the
// work area facing probe_normal, so the panels' lux add up.
NamedPanel readEarthshinePanel(const std::string& name, ConfigReader& p, const Eigen::Vector3d& work_area_world,
                               const Eigen::Vector3d& probe_normal, bool& enabled) {
  PanelKeys keys;
  readOptions(p, keys);
  NamedPanel np{name, keys.panel};
  render::PanelDesc& panel = np.panel;
  panel.world_from_light = Eigen::Isometry3d::Identity();
  panel.world_from_light.translation() = keys.position_world_m;
  panel.world_from_light.linear() = aimZ(keys.position_world_m, work_area_world);
  panel.tint = readTint(p, panel.tint);
  using Stated = render::PanelEmission::Stated;
  int given = 0;
  Stated stated = Stated::kLuminance;
  for (const Stated s : {Stated::kIlluminance, Stated::kLuminance, Stated::kFlux})
    if (p.has(render::emissionKey(s))) ++given, stated = s;
  if (given != 1) p.fail("illuminance_lux", "exactly one of illuminance_lux, luminance_cd_m2, flux_lm");
  panel.emission = {stated, p.requiredNumber(render::emissionKey(stated))};
  if (stated == Stated::kIlluminance) panel.emission.probe_point_world = work_area_world, panel.emission.probe_normal_world = probe_normal;
  try {
    panel.check();
  } catch (const OptionError& e) {
    if (e.field() == "world_from_light")
      p.failAtField("position_world_m", "a panel position in front of the work-area probe", "one behind it");
    p.failAtField(e.field(), e.expected(), e.got());
  }
  enabled = keys.enabled;
  return np;
}

// The light beside the camera, aimed at the work area.
render::SpotDesc readColocated(ConfigReader& co, const BenchGeometry& bench, const Eigen::Vector3d& work_area_world, bool& enabled,
                               Eigen::Vector3d& offset_from_cam_m) {
  ColocatedKeys keys;
  readOptions(co, keys);
  render::SpotDesc s = keys.spot;
  const Eigen::Vector3d position = bench.world_from_cam * keys.offset_from_cam_m;
  s.world_from_light = Eigen::Isometry3d::Identity();
  s.world_from_light.translation() = position;
  s.world_from_light.linear() = aimZ(position, work_area_world);
  s.tint = readTint(co, s.tint);
  using Stated = render::SpotEmission::Stated;
  const char *intensity = render::emissionKey(Stated::kIntensity), *flux = render::emissionKey(Stated::kFlux);
  if (co.has(intensity) && co.has(flux)) co.fail(flux, "either intensity_cd or flux_lm, not both");
  if (co.has(flux)) s.emission = {Stated::kFlux, co.requiredNumber(flux)};
  co.check(s);
  enabled = keys.enabled, offset_from_cam_m = keys.offset_from_cam_m;
  return s;
}

BenchLighting readLighting(ConfigReader r, const BenchGeometry& bench) {
  BenchLighting l;
  l.work_area_world = r.vector<3>("work_area_world_m", l.work_area_world);
  ConfigReader sun = r.section("sun");
  bool enabled = true;
  const render::SunDesc sun_desc = readSun(sun, l.work_area_world, enabled);
  if (enabled) l.sun = sun_desc;

  ConfigReader es = r.section("earthshine");
  // The probe faces the camera by default, as the mock-up's front face does.
  const Eigen::Vector3d cam = bench.world_from_cam.translation();
  const Eigen::Vector3d probe_normal = es.vector<3>("probe_normal_world", (cam - l.work_area_world).normalized());
  for (auto& [name, p] : es.namedSections("panels")) {
    NamedPanel np = readEarthshinePanel(name, p, l.work_area_world, probe_normal, enabled);
    if (enabled) l.earthshine.push_back(std::move(np));
  }

  ConfigReader co = r.section("colocated");
  Eigen::Vector3d colocated_offset;
  const render::SpotDesc spot = readColocated(co, bench, l.work_area_world, enabled, colocated_offset);
  if (enabled) l.colocated = spot, l.colocated_offset_from_cam_m = colocated_offset;
  return l;
}

// A model that brings its own port must bring the port the ground truth describes.
void checkModelPort(ConfigReader& r, const MockupLook& look, const BenchGeometry& bench) {
  for (const auto& p : *look.model) {
    if (p.node != "ring") continue;
    const Eigen::Isometry3d ring_from_mockup = bench.mockup_from_ring.inverse();
    double r_min = std::numeric_limits<double>::infinity(), r_max = 0.0, z_max = 0.0;
    for (const auto& v : p.mesh.positions) {
      const Eigen::Vector3d q = ring_from_mockup * v.cast<double>();
      r_min = std::min(r_min, q.head<2>().norm()), r_max = std::max(r_max, q.head<2>().norm()), z_max = std::max(z_max, std::abs(q.z()));
    }
    // 0.5 mm: well under a pixel at the bench's ranges, well over float round-off.
    constexpr double kTolerance = 5e-4;
    if (std::abs(r_min - bench.port.innerRadius()) > kTolerance || std::abs(r_max - bench.port.outerRadius()) > kTolerance ||
        z_max > kTolerance)
      r.fail("model",
             fmt::format("a ring node matching mockup.port and mockup_from_ring (radii {:.4f}–{:.4f} m in z = 0), but {} has radii "
                         "{:.4f}–{:.4f} m, {:.4f} m off the plane (regenerate it with `leosim assets`)",
                         bench.port.innerRadius(), bench.port.outerRadius(), look.model_file.string(), r_min, r_max, z_max));
  }
}

MockupLook readMockupLook(ConfigReader r, ConfigReader room, const BenchGeometry& bench) {
  MockupLook look;
  LookKeys look_keys{look.bus_size_m, look.mylar_roughness_u, look.mylar_roughness_v, look.port_body_albedo};
  readOptions(r, look_keys);
  RoomKeys room_keys{look.wall_albedo};
  readOptions(room, room_keys);
  if (r.has("model")) {
    look.model_file = r.requiredPath("model");
    try {
      look.model = std::make_shared<const std::vector<render::GltfPrimitive>>(render::loadGltfMeshes(look.model_file));
    } catch (const InputError& e) {
      r.fail("model", std::string("a readable glTF 2.0 mock-up (") + e.what() + ")");
    }
    ConfigReader materials = r.section("materials");
    std::string known;
    for (const auto& n : benchMaterialNames()) known += (known.empty() ? "" : ", ") + n;
    for (const auto& p : *look.model) {
      if (look.model_materials.count(p.material)) continue;
      const std::string key = p.material.empty() ? "unnamed" : p.material;
      if (!materials.has(key))
        r.fail("materials",
               fmt::format("a bench material for the glTF material '{}' of {} (one of {})", key, look.model_file.string(), known));
      look.model_materials[p.material] = materials.requiredChoice(key, benchMaterialNames());
    }
    checkModelPort(r, look, bench);
  }
  return look;
}

// The trajectory: waypoints or a generator, built against the bench (its errors point at the
// waypoint, or at the generator's section); "none" without one.
void readTrajectory(ConfigReader& root, Scenario& s) {
  if (root.has("trajectory")) {
    ConfigReader tr = root.section("trajectory");
    TrajectorySpec spec;
    s.trajectory_kind =
        tr.choice("generator", s.trajectory_kind, {"waypoints", "approach", "fly_around", "tilt_sweep", "slow_drift", "random"});
    spec = s.trajectory_kind == "waypoints" ? readWaypoints(tr) : readGenerator(tr, s.trajectory_kind, s.trajectory_generators);
    readOptions(tr, s.trajectory_timing);
    spec.timing = s.trajectory_timing;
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
}

}  // namespace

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
  // An empty file would otherwise be a bench of built-in defaults without a trajectory: a run of
  // nothing that "succeeds".
  if (s.resolved->entries.empty())
    throw ConfigError(SourceLocation{file.string(), 1, 1},
                      "expected a scenario's settings (for example extends: scenes/leo_bench.yaml and a trajectory), got an empty file");
  ConfigReader root(*s.resolved, "");
  s.name = root.string("name", file.stem().string());
  s.seed = root.unsignedInteger("seed", s.seed);

  ConfigReader camera = root.section("camera");
  s.bench.camera = readCamera(camera, s.camera_lens);
  ConfigReader cam_pose = camera.section("world_from_cam");
  s.bench.world_from_cam = readTransform(cam_pose, s.bench.world_from_cam);

  ConfigReader robot = root.section("robot");
  ConfigReader base_pose = robot.section("world_from_base");
  s.bench.world_from_base = readTransform(base_pose, s.bench.world_from_base);

  ConfigReader mockup = root.section("mockup");
  ConfigReader mount = mockup.section("flange_from_mockup");
  s.bench.flange_from_mockup = readTransform(mount, s.bench.flange_from_mockup);
  ConfigReader ring_pose = mockup.section("mockup_from_ring");
  s.bench.mockup_from_ring = readTransform(ring_pose, s.bench.mockup_from_ring);
  {
    ConfigReader port = mockup.section("port");
    readOptions(port, s.bench.port);
  }

  s.look = readMockupLook(mockup.section("look"), root.section("room"), s.bench);
  s.look.augmentation = readAugmentation(mockup.section("augmentation"));
  RobotKeys robot_keys{s.bench.home_q, s.bench.limits, s.look.render_robot, s.look.robot_albedo};
  readOptions(robot, robot_keys);
  s.lighting = readLighting(root.section("lights"), s.bench);
  // What the sensor takes from the camera and the scenario, set before its keys are read and checked.
  s.optics.f_number = s.bench.camera.f_number;
  s.dvs.width = s.aps.width = s.bench.camera.width_px;
  s.dvs.height = s.aps.height = s.bench.camera.height_px;
  s.dvs.seed = s.aps.seed = s.seed;
  s.aps.pixel_pitch_m = s.bench.camera.pixel_pitch_m;
  ConfigReader sensor = root.section("sensor");
  // The old `aps.pixel_pitch_m` may only repeat the camera's (refused before its warning, so that a
  // bad file gets one line).
  if (ConfigReader aps = sensor.section("aps");
      aps.has("pixel_pitch_m") && aps.number("pixel_pitch_m", s.aps.pixel_pitch_m) != s.aps.pixel_pitch_m)
    aps.fail("pixel_pitch_m", fmt::format("the camera's pixel pitch, {:g} m (camera.pixel_pitch_um: the APS's pixels are the camera's)",
                                          s.aps.pixel_pitch_m));
  SensorKeys sensor_keys{s.optics, s.dvs, s.aps_enabled, s.aps};
  readOptions(sensor, sensor_keys);
  s.detection = readDetection(root.section("detect"), s.bench.port, s.seed, s.model);
  {
    ConfigReader run = root.section("run");
    readRunOptions(run, s.run);
  }

  readTrajectory(root, s);
  rejectUnusedKeys(*s.resolved);
  return s;
}

}  // namespace leo::sim
