#include "leo/sim/run/run_manifest.h"

#include <cstdlib>
#include <ctime>

#include "leo/core/atomic_file.h"
#include "leo/core/build_info.h"
#include "leo/sim/config/option_json.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/config/augmentation_config.h"
#include "leo/sim/config/bench_config.h"
#include "leo/sim/config/lights_config.h"
#include "leo/sim/config/sensor_config.h"

namespace leo::sim {

nlohmann::json configToJson(const ConfigNode& node) {
  switch (node.kind) {
    case ConfigNode::Kind::kNull: return nullptr;
    case ConfigNode::Kind::kScalar: {
      if (node.scalar == "true") return true;
      if (node.scalar == "false") return false;
      char* end = nullptr;
      const double d = std::strtod(node.scalar.c_str(), &end);
      if (!node.scalar.empty() && *end == '\0') return d;
      return node.scalar;
    }
    case ConfigNode::Kind::kSequence: {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& item : node.items) a.push_back(configToJson(*item));
      return a;
    }
    case ConfigNode::Kind::kMap: {
      nlohmann::json o = nlohmann::json::object();
      for (const auto& e : node.entries) o[e.key] = configToJson(*e.value);
      return o;
    }
  }
  return nullptr;
}

std::string isoTimestampUtc(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

RunManifest::RunManifest(std::string command, const std::filesystem::path& config_file, const ConfigNode* resolved, std::uint64_t seed) {
  const BuildInfo& b = buildInfo();
  doc_["command"] = std::move(command);
  doc_["config_file"] = config_file.string();
  doc_["config"] = resolved ? configToJson(*resolved) : nlohmann::json(nullptr);
  doc_["seed"] = seed;
  doc_["leosim"] = {{"version", b.version}, {"git_hash", b.git_hash}, {"build_type", b.build_type}};
  nlohmann::json deps = nlohmann::json::object();
  for (const auto& [name, version] : b.dependencies) deps[name] = version;
  doc_["dependencies"] = deps;
  doc_["started_utc"] = isoTimestampUtc(std::chrono::system_clock::now());
  doc_["finished_utc"] = nullptr;
}

void RunManifest::write(const std::filesystem::path& run_dir, bool finished) {
  if (finished) doc_["finished_utc"] = isoTimestampUtc(std::chrono::system_clock::now());
  writeFileAtomically(run_dir / "manifest.json", doc_.dump(2) + "\n");
}

namespace {
// The generator's options and the timing (waypoints are the file's own, in the manifest's "scenario").
nlohmann::json trajectoryOptionsJson(const Scenario& s) {
  nlohmann::json j = {{"generator", s.trajectory_kind}};
  j.update(optionsJson(s.trajectory_timing));
  const TrajectoryGenerators& g = s.trajectory_generators;
  if (s.trajectory_kind == "approach") j["approach"] = optionsJson(g.approach);
  if (s.trajectory_kind == "fly_around") j["fly_around"] = optionsJson(g.fly_around);
  if (s.trajectory_kind == "tilt_sweep") j["tilt_sweep"] = optionsJson(g.tilt_sweep);
  if (s.trajectory_kind == "slow_drift") j["slow_drift"] = optionsJson(g.slow_drift);
  if (s.trajectory_kind == "random") j["random"] = optionsJson(g.random);
  return j;
}

// A transform as a config writes it (quaternion_wxyz reads back to the same rotation).
nlohmann::json transformJson(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return {{"translation_m", columnJson<3>(t.translation())}, {"rotation", {{"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}}}};
}

// The lens preset, the intrinsics and the camera's place.
// GCC 12 takes the copied std::optional<Eigen::Vector2d> (principal_point_px) for uninitialised once
// this is inlined (a false positive: the archive reads it only when it holds a value).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
nlohmann::json cameraOptionsJson(const Scenario& s) {
  std::string lens = s.camera_lens;
  render::CameraIntrinsics camera = s.bench.camera;
  nlohmann::json j = optionsJson(CameraKeys{lens, camera});
  j["world_from_cam"] = transformJson(s.bench.world_from_cam);
  return j;
}
#pragma GCC diagnostic pop

// The mock-up's look: the box's numbers, or the glTF model and its material map.
nlohmann::json lookOptionsJson(const MockupLook& look) {
  Eigen::Vector3d bus_size_m = look.bus_size_m;
  double roughness_u = look.mylar_roughness_u, roughness_v = look.mylar_roughness_v, port_body_albedo = look.port_body_albedo;
  nlohmann::json j = optionsJson(LookKeys{bus_size_m, roughness_u, roughness_v, port_body_albedo});
  if (!look.model_file.empty()) {
    j["model"] = look.model_file.string();
    j["materials"] = look.model_materials;
  }
  return j;
}

// Every panel the scene describes, and which one is worn where.
nlohmann::json augmentationOptionsJson(const Augmentation& a) {
  nlohmann::json panels = nlohmann::json::object();
  for (const auto& [name, material] : a.panels) {
    render::MaterialDesc m = material;
    nlohmann::json pj = optionsJson(PanelMaterialKeys(m));
    if (!m.albedo_texture.empty()) pj["albedo_texture"] = m.albedo_texture;
    if (!m.normal_texture.empty()) pj["normal_texture"] = m.normal_texture;
    panels[name] = std::move(pj);
  }
  const bool worn = a.placement != Augmentation::Placement::kNone;
  return {{"panel", worn ? a.panel : Augmentation::kNoPanel},
          {"placement", worn ? a.placementName() : Augmentation::kDefaultPlacement},
          {"patch_size_m", a.patch_size_m},
          {"patch_radius_m", a.patch_radius_m},
          {"panels", std::move(panels)}};
}

// A light's colour as the unit-luminance tint it resolved to (cct_k or tint_rgb in the file).
nlohmann::json tintJson(const render::Rgb& tint) { return columnJson<3>(tint.matrix()); }

// The lights as their keys: the stated brightness under the key it was stated with, each light's
// place as the keys that put it there; a disabled light as {enabled: false} (it is not kept).
nlohmann::json lightsOptionsJson(const Scenario& s) {
  const BenchLighting& l = s.lighting;
  nlohmann::json j = {{"work_area_world_m", columnJson(l.work_area_world)}};
  if (l.sun) {
    SunKeys k;
    k.sun = *l.sun, k.direction_to_sun_world = l.sun->direction_to_sun_world;
    k.aperture_radius_m = l.sun->aperture_radius_m, k.distance_m = l.sun->aperture_distance_m;
    j["sun"] = optionsJson(k);
    j["sun"]["tint_rgb"] = tintJson(l.sun->tint);
  } else {
    j["sun"] = {{"enabled", false}};
  }
  nlohmann::json panels = nlohmann::json::object();
  for (const NamedPanel& p : l.earthshine) {
    PanelKeys k;
    k.panel = p.panel, k.position_world_m = p.panel.world_from_light.translation();
    nlohmann::json pj = optionsJson(k);
    const render::PanelEmission& e = p.panel.emission;
    pj[render::emissionKey(e.stated)] = e.value;
    if (e.scale != 1.0) pj["scale"] = e.scale;  // a study's factor (the run's variant), not a key
    pj["tint_rgb"] = tintJson(p.panel.tint);
    panels[p.name] = std::move(pj);
  }
  j["earthshine"] = {{"panels", panels}};
  // The probe the panels' lux are stated on (unused, so not recorded, when none is stated in lux).
  for (const NamedPanel& p : l.earthshine)
    if (p.panel.emission.stated == render::PanelEmission::Stated::kIlluminance) {
      j["earthshine"]["probe_normal_world"] = columnJson(p.panel.emission.probe_normal_world);
      break;
    }
  if (l.colocated) {
    ColocatedKeys k;
    k.spot = *l.colocated, k.offset_from_cam_m = l.colocated_offset_from_cam_m;
    nlohmann::json cj = optionsJson(k);
    // The visit records the value as intensity_cd; a flux is recorded under its own key.
    const render::SpotEmission& e = l.colocated->emission;
    if (e.stated != render::SpotEmission::Stated::kIntensity) cj.erase("intensity_cd"), cj[render::emissionKey(e.stated)] = e.value;
    cj["tint_rgb"] = tintJson(l.colocated->tint);
    j["colocated"] = std::move(cj);
  } else {
    j["colocated"] = {{"enabled", false}};
  }
  return j;
}

}  // namespace

nlohmann::json scenarioOptionsJson(const Scenario& s) {
  // The archives visit non-const fields (reading writes through them): the sensor's are copied.
  eventcam::OpticsOptions optics = s.optics;
  eventcam::DvsOptions dvs = s.dvs;
  bool aps_enabled = s.aps_enabled;
  eventcam::ApsOptions aps = s.aps;
  Joints home_q = s.bench.home_q;
  Ur5eLimits limits = s.bench.limits;
  bool render_robot = s.look.render_robot;
  double robot_albedo = s.look.robot_albedo;
  double wall_albedo = s.look.wall_albedo;
  nlohmann::json j = {{"name", s.name},
                      {"seed", s.seed},
                      {"camera", cameraOptionsJson(s)},
                      {"robot", optionsJson(RobotKeys{home_q, limits, render_robot, robot_albedo})},
                      {"mockup",
                       {{"flange_from_mockup", transformJson(s.bench.flange_from_mockup)},
                        {"mockup_from_ring", transformJson(s.bench.mockup_from_ring)},
                        {"port", optionsJson(s.bench.port)},
                        {"look", lookOptionsJson(s.look)},
                        {"augmentation", augmentationOptionsJson(s.look.augmentation)}}},
                      {"room", optionsJson(RoomKeys{wall_albedo})},
                      {"lights", lightsOptionsJson(s)},
                      {"sensor", optionsJson(SensorKeys{optics, dvs, aps_enabled, aps})},
                      {"detect", optionsJson(s.detection)}};
  j["robot"]["world_from_base"] = transformJson(s.bench.world_from_base);
  if (s.trajectory_kind != "none") j["trajectory"] = trajectoryOptionsJson(s);
  return j;
}

}  // namespace leo::sim
