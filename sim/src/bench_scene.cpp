#include "leo/sim/bench_scene.h"

#include <fmt/format.h>

#include <algorithm>

#include <Eigen/Geometry>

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
  d.shapes.push_back({"ur5e_base", render::transformed(segment({0.0, 0.0, 0.0}, {0.0, 0.0, 0.09}, 0.15), bench.world_from_base), material, kRobot, ""});
}

}  // namespace

render::GroupPoses benchGroupPoses(const BenchGeometry& bench, const Joints& q) {
  render::GroupPoses poses{{"mockup", bench.worldFromMockup(q)}};
  const auto links = Ur5e::baseFromLinks(q);
  for (int i = 1; i <= 6; ++i) poses[linkGroup(i)] = bench.world_from_base * links[static_cast<size_t>(i)];
  return poses;
}

const std::vector<std::string>& benchMaterialNames() {
  static const std::vector<std::string> names{"black_wall", "port_body", "mylar", "retroreflective_tape", "aluminium", "white_paint"};
  return names;
}

render::SceneDescription buildBenchScene(const BenchGeometry& bench, const BenchLighting& lighting, const MockupLook& look) {
  using render::makeBox;
  using render::makeRectangle;
  using render::transformed;
  render::SceneDescription d;
  d.materials.push_back(lambert("black_wall", look.wall_albedo));            // 0
  d.materials.push_back(lambert("port_body", look.port_body_albedo));        // 1
  render::MaterialDesc mylar;                                                 // 2
  mylar.name = "mylar";
  mylar.kind = render::MaterialDesc::Kind::kConductor;
  mylar.metal = "Al";
  mylar.roughness_u = look.mylar_roughness_u, mylar.roughness_v = look.mylar_roughness_v;
  d.materials.push_back(mylar);
  render::MaterialDesc retro;                                                 // 3
  retro.name = "retroreflective_tape";
  retro.kind = render::MaterialDesc::Kind::kRetroreflector;
  d.materials.push_back(retro);
  render::MaterialDesc aluminium = mylar;                                     // 4: bare panels
  aluminium.name = "aluminium";
  aluminium.roughness_u = aluminium.roughness_v = 0.02;
  d.materials.push_back(aluminium);
  d.materials.push_back(lambert("white_paint", 0.8));                         // 5
  d.materials.push_back(lambert("robot_paint", look.robot_albedo));           // 6

  // Room: a 6 × 6 × 3 m black box around the bench, and the optical table under the camera.
  const Eigen::Vector3d room_centre(0.8, 0.0, 1.3);
  d.shapes.push_back({"room", transformed(makeBox({6.0, 6.0, 3.0}), translation(room_centre)), 0, kRoom, ""});
  const Eigen::Vector3d cam = bench.world_from_cam.translation();
  d.shapes.push_back({"optical_table", transformed(makeBox({0.9, 0.9, 0.1}), translation({cam.x() - 0.2, cam.y(), cam.z() - 0.25})), 0, kTable, ""});

  // Mock-up frame: origin at the front-face centre, z out of the face.
  if (look.model) {
    for (const auto& p : *look.model) {
      const auto& names = benchMaterialNames();
      const auto it = std::find(names.begin(), names.end(), look.model_materials.at(p.material));
      d.shapes.push_back({p.node, p.mesh, static_cast<int>(it - names.begin()), kMockupBody, "mockup"});
    }
  } else {
    const Eigen::Vector3d bus = look.bus_size_m;
    d.shapes.push_back({"bus", transformed(makeBox(bus), translation({0, 0, -0.5 * bus.z()})), 2, kMockupBody, "mockup"});
  }
  const DockingPortGeometry& port = bench.port;
  const Eigen::Isometry3d& mockup_from_ring = bench.mockup_from_ring;
  if (port.present) {
    // The port body fills the ring's inside, standing proud of the face up to the ring plane.
    const double proud = std::max(1e-3, mockup_from_ring.translation().z());
    d.shapes.push_back({"port_body",
                        transformed(makeBox({1.6 * port.innerRadius(), 1.6 * port.innerRadius(), proud}),
                                    mockup_from_ring * translation({0, 0, -0.5 * proud - 1e-4})),
                        1, kPortBody, "mockup"});
    d.shapes.push_back({"ring", transformed(render::makeAnnulus(port.innerRadius(), port.outerRadius(), 256), mockup_from_ring * translation({0, 0, 1e-4})),
                        3, kRing, "mockup"});
    for (int i = 0; i < 3; ++i) {
      const auto c = port.markerCorners(i);
      render::TriangleMesh quad;
      for (const auto& p : c) quad.positions.push_back((mockup_from_ring * (p + Eigen::Vector3d(0, 0, 1e-4))).cast<float>());
      quad.normals.assign(4, (mockup_from_ring.linear() * Eigen::Vector3d::UnitZ()).cast<float>());
      quad.triangles = {{0, 1, 2}, {0, 2, 3}};
      d.shapes.push_back({"marker_" + std::to_string(i), quad, 3, kMarkers, "mockup"});
    }
  }

  if (look.render_robot) addRobot(d, bench, 6);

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

void addBenchMasks(render::Frame& frame) {
  frame.masks.emplace_back("ring", objectMask(frame, {kRing}));
  frame.masks.emplace_back("markers", objectMask(frame, {kMarkers}));
  frame.masks.emplace_back("mockup", mockupMask(frame));
}

}  // namespace leo::sim
