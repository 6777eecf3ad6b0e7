#include "leo/sim/bench_scene.h"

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

}  // namespace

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

  if (lighting.sun) d.suns.push_back(*lighting.sun);
  for (const auto& p : lighting.earthshine) d.panels.push_back(p.panel);
  if (lighting.colocated) d.spots.push_back(*lighting.colocated);
  return d;
}

void addBenchMasks(render::Frame& frame) {
  auto mask = [&](std::initializer_list<std::uint32_t> ids) {
    std::vector<std::uint8_t> m(frame.object_id.size());
    for (size_t i = 0; i < m.size(); ++i) m[i] = std::find(ids.begin(), ids.end(), frame.object_id[i]) != ids.end();
    return m;
  };
  frame.masks.emplace_back("ring", mask({kRing}));
  frame.masks.emplace_back("markers", mask({kMarkers}));
  frame.masks.emplace_back("mockup", mask({kMockupBody, kPortBody, kRing, kMarkers}));
}

}  // namespace leo::sim
