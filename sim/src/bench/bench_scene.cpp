#include "leo/sim/bench/bench_scene.h"

#include "leo/sim/bench/docking_port_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include <Eigen/Geometry>
#include "leo/core/angle.h"

namespace leo::sim {
namespace {

render::MaterialDesc lambert(const std::string& name, double albedo) {
  render::MaterialDesc m;
  m.name = name;
  m.kind = render::MaterialDesc::Kind::kLambertian;
  m.albedo = render::Rgb::Constant(albedo);
  return m;
}

Eigen::Isometry3d translation(const Eigen::Vector3d& t) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.translation() = t;
  return x;
}

// A box of square cross-section `thickness` from a to b (the simplified shape of a link segment).
render::TriangleMesh segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double thickness) {
  const Eigen::Vector3d d = b - a;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), d.normalized()).toRotationMatrix();
  pose.translation() = 0.5 * (a + b);
  return render::transformed(render::makeBox({d.norm() + thickness, thickness, thickness}), pose);
}

std::string linkGroup(int i) { return "ur5e_link" + std::to_string(i); }

// The UR5e's links as boxes along the DH chain, each in its own link frame: link i joins frame i-1
// to frame i, which in frame i-1 turned by θi is the fixed path (0,0,0) → (0,0,di) → (ai,0,di).
void addRobot(render::SceneDescription& d, const BenchGeometry& bench, int material) {
  const auto& dh = Ur5e::dh();
  for (int i = 1; i <= 6; ++i) {
    const DhRow& r = dh[static_cast<size_t>(i - 1)];
    Eigen::Isometry3d turned_from_link = Eigen::Isometry3d::Identity();  // Tz(d) · Tx(a) · Rx(α)
    turned_from_link.translation() = Eigen::Vector3d(r.a_m, 0.0, r.d_m);
    turned_from_link.linear() = Eigen::AngleAxisd(r.alpha_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Isometry3d link_from_turned = turned_from_link.inverse();
    const double t = i <= 3 ? 0.09 : 0.075;  // upper arm and forearm are stouter than the wrist
    std::vector<render::TriangleMesh> parts;
    const Eigen::Vector3d knee(0.0, 0.0, r.d_m), end(r.a_m, 0.0, r.d_m);
    if (std::abs(r.d_m) > 1e-6) parts.push_back(render::transformed(segment(Eigen::Vector3d::Zero(), knee, t), link_from_turned));
    if (std::abs(r.a_m) > 1e-6) parts.push_back(render::transformed(segment(knee, end, t), link_from_turned));
    // The joint housing: a short block around the joint's axis (z of frame i-1, so z here too).
    parts.push_back(render::transformed(segment({0.0, 0.0, -0.06}, {0.0, 0.0, 0.06}, t + 0.01), link_from_turned));
    for (size_t k = 0; k < parts.size(); ++k)
      d.shapes.push_back({fmt::format("{}_{}", linkGroup(i), k), parts[k], material, kRobot, linkGroup(i)});
  }
  // The base: static, on the table, around joint 1's axis.
  d.shapes.push_back(
      {"ur5e_base", render::transformed(segment({0.0, 0.0, 0.0}, {0.0, 0.0, 0.09}, 0.15), bench.world_from_base), material, kRobot, ""});
}

// What the camera can see of the lights besides their emitting faces: the sun lamp's body behind
// its aperture and each Earthshine panel's housing, whose 3 cm rim frames the diffuser. Black
// anodised (the wall material); just behind the emitters, so no light leaves through them.
void addLampHousings(render::SceneDescription& d, const BenchLighting& lighting) {
  if (lighting.sun && lighting.sun->aperture_radius_m > 0.0) {
    const render::SunDesc& sun = *lighting.sun;
    const Eigen::Vector3d to_sun = sun.direction_to_sun_world.normalized();
    Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();
    world_from_body.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), to_sun).toRotationMatrix();
    const double depth = 0.5;
    world_from_body.translation() = sun.aperture_target + to_sun * (sun.aperture_distance_m + 0.01 + 0.5 * depth);
    const double side = 2.4 * sun.aperture_radius_m;
    d.shapes.push_back({"sun_lamp_body", render::transformed(render::makeBox({side, side, depth}), world_from_body), 0, kLampHousing, ""});
  }
  for (size_t i = 0; i < lighting.earthshine.size(); ++i) {
    const render::PanelDesc& p = lighting.earthshine[i].panel;
    const double depth = 0.05, rim = 0.03;
    const Eigen::Isometry3d world_from_housing = p.world_from_light * translation({0.0, 0.0, -0.005 - 0.5 * depth});
    d.shapes.push_back({"earthshine_housing_" + lighting.earthshine[i].name,
                        render::transformed(render::makeBox({p.width_m + 2 * rim, p.height_m + 2 * rim, depth}), world_from_housing), 0,
                        kLampHousing, ""});
  }
}

}  // namespace

render::GroupPoses benchGroupPoses(const BenchGeometry& bench, const Joints& q, bool robot_rendered) {
  render::GroupPoses poses{{"mockup", bench.worldFromMockup(q)}};
  if (!robot_rendered) return poses;  // robot.render: false leaves the links out of the scene
  const auto links = Ur5e::baseFromLinks(q);
  for (int i = 1; i <= 6; ++i) poses[linkGroup(i)] = bench.world_from_base * links[static_cast<size_t>(i)];
  return poses;
}

void Augmentation::choose(const std::string& name, Placement where) {
  if (name == kNoPanel) {
    panel = name, placement = Placement::kNone;
    return;
  }
  const auto it = std::find_if(panels.begin(), panels.end(), [&](const auto& p) { return p.first == name; });
  if (it == panels.end()) throw std::invalid_argument("augmentation panel '" + name + "' is not described");
  panel = name, material = it->second, placement = where;
}

std::string Augmentation::placementName() const {
  return placement == Placement::kReplaceMylar ? "replace_mylar" : placement == Placement::kAroundPort ? "around_port" : "none";
}

std::uint32_t mockupObjectId(const std::string& node) {
  if (node == "ring") return kRing;
  if (node == "port_body") return kPortBody;
  if (node.rfind("marker_", 0) == 0) return kMarkers;
  return kMockupBody;
}

namespace {

// The bench's materials: shapes refer to them by index, benchMaterialNames()' first, then the
// robot's paint (kRobotPaint).
constexpr int kRobotPaint = 6;
void addBenchMaterials(render::SceneDescription& d, const MockupLook& look) {
  d.materials.push_back(lambert("black_wall", look.wall_albedo));      // 0
  d.materials.push_back(lambert("port_body", look.port_body_albedo));  // 1
  render::MaterialDesc mylar;                                          // 2
  mylar.name = "mylar";
  mylar.kind = render::MaterialDesc::Kind::kConductor;
  mylar.metal = "Al";
  mylar.roughness_u = look.mylar_roughness_u, mylar.roughness_v = look.mylar_roughness_v;
  d.materials.push_back(mylar);
  render::MaterialDesc retro;  // 3
  retro.name = "retroreflective_tape";
  retro.kind = render::MaterialDesc::Kind::kRetroreflector;
  d.materials.push_back(retro);
  render::MaterialDesc aluminium = mylar;  // 4: bare panels
  aluminium.name = "aluminium";
  aluminium.roughness_u = aluminium.roughness_v = 0.02;
  d.materials.push_back(aluminium);
  d.materials.push_back(lambert("white_paint", 0.8));                // 5
  d.materials.push_back(lambert("robot_paint", look.robot_albedo));  // 6
}

// A worn panel: in place of the Mylar, or as three patches between the markers.
void addAugmentation(render::SceneDescription& d, const BenchGeometry& bench, const Augmentation& aug) {
  if (aug.placement == Augmentation::Placement::kReplaceMylar) {
    d.materials[2] = aug.material;  // every surface mapped to mylar now wears the panel
  } else if (aug.placement == Augmentation::Placement::kAroundPort) {
    d.materials.push_back(aug.material);
    const int material = static_cast<int>(d.materials.size() - 1);
    for (int i = 0; i < 3; ++i) {
      // Midway between markers i and i+1, flat on the face, 4 mm proud so no Mylar fold pokes through.
      const double a = radiansFromDegrees(bench.port.marker_angles_deg[static_cast<size_t>(i)] + 60.0);
      Eigen::Isometry3d mockup_from_patch = Eigen::Isometry3d::Identity();
      mockup_from_patch.linear() = bench.mockup_from_ring.linear() * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const Eigen::Vector3d centre =
          bench.mockup_from_ring * Eigen::Vector3d(aug.patch_radius_m * std::cos(a), aug.patch_radius_m * std::sin(a), 0.0);
      mockup_from_patch.translation() = Eigen::Vector3d(centre.x(), centre.y(), 0.004);
      d.shapes.push_back({"augmentation_" + std::to_string(i),
                          render::transformed(render::makeRectangle(aug.patch_size_m, aug.patch_size_m), mockup_from_patch), material,
                          kMockupBody, "mockup"});
    }
  }
}

}  // namespace

render::SceneDescription buildBenchScene(const BenchGeometry& bench, const BenchLighting& lighting, const MockupLook& look) {
  using render::makeBox;
  using render::transformed;
  render::SceneDescription d;
  addBenchMaterials(d, look);

  // Room: a 6 × 6 × 3 m black box around the bench, and the optical table under the camera.
  const Eigen::Vector3d room_centre(0.8, 0.0, 1.3);
  d.shapes.push_back({"room", transformed(makeBox({6.0, 6.0, 3.0}), translation(room_centre)), 0, kRoom, ""});
  const Eigen::Vector3d cam = bench.world_from_cam.translation();
  d.shapes.push_back(
      {"optical_table", transformed(makeBox({0.9, 0.9, 0.1}), translation({cam.x() - 0.2, cam.y(), cam.z() - 0.25})), 0, kTable, ""});

  // Mock-up frame: origin at the front-face centre, z out of the face. A model that carries its own
  // port (a "ring" node, as the generated asset does) replaces the procedural one; the port's
  // nodes are dropped for the port-less variant.
  const auto& names = benchMaterialNames();
  auto addMockupPrimitive = [&](const render::GltfPrimitive& p, const std::string& bench_material) {
    if (isPortNode(p.node) && !bench.port.present) return;
    const auto it = std::find(names.begin(), names.end(), bench_material);
    d.shapes.push_back({p.node, p.mesh, static_cast<int>(it - names.begin()), mockupObjectId(p.node), "mockup"});
  };
  bool model_has_port = false;
  if (look.model) {
    for (const auto& p : *look.model) {
      addMockupPrimitive(p, look.model_materials.at(p.material));
      model_has_port = model_has_port || p.node == "ring";
    }
  } else {
    const Eigen::Vector3d bus = look.bus_size_m;
    addMockupPrimitive({"bus", "mylar", transformed(makeBox(bus), translation({0, 0, -0.5 * bus.z()}))}, "mylar");
  }
  if (!model_has_port)
    for (const auto& p : makeDockingPortPrimitives(bench.port, bench.mockup_from_ring)) addMockupPrimitive(p, p.material);

  addAugmentation(d, bench, look.augmentation);

  if (look.render_robot) addRobot(d, bench, kRobotPaint);

  addLampHousings(d, lighting);
  if (lighting.sun) d.suns.push_back(*lighting.sun);
  for (const auto& p : lighting.earthshine) d.panels.push_back(p.panel);
  if (lighting.colocated) d.spots.push_back(*lighting.colocated);
  return d;
}

namespace {
std::vector<std::uint8_t> objectMask(const render::Frame& frame, std::initializer_list<std::uint32_t> ids) {
  std::vector<std::uint8_t> m(frame.object_id.size());
  for (size_t i = 0; i < m.size(); ++i) m[i] = std::find(ids.begin(), ids.end(), frame.object_id[i]) != ids.end();
  return m;
}
}  // namespace

std::vector<std::uint8_t> mockupMask(const render::Frame& frame) { return objectMask(frame, {kMockupBody, kPortBody, kRing, kMarkers}); }
std::vector<std::uint8_t> ringMask(const render::Frame& frame) { return objectMask(frame, {kRing}); }

void addBenchMasks(render::Frame& frame) {
  frame.masks.emplace_back("ring", ringMask(frame));
  frame.masks.emplace_back("markers", objectMask(frame, {kMarkers}));
  frame.masks.emplace_back("mockup", mockupMask(frame));
}

}  // namespace leo::sim
