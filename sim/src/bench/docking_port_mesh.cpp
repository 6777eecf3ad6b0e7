#include "leo/sim/bench/docking_port_mesh.h"

#include <algorithm>

namespace leo::sim {
namespace {
Eigen::Isometry3d translation(const Eigen::Vector3d& t) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.translation() = t;
  return x;
}
}  // namespace

std::vector<render::GltfPrimitive> makeDockingPortPrimitives(const DockingPortGeometry& port, const Eigen::Isometry3d& mockup_from_ring) {
  std::vector<render::GltfPrimitive> out;
  // The body fills the ring's inside, standing proud of the face up to the ring plane; the ring and
  // markers sit 0.1 mm above it so they win the depth test.
  const double proud = std::max(1e-3, mockup_from_ring.translation().z());
  out.push_back({"port_body", "port_body",
                 render::transformed(render::makeBox({1.6 * port.innerRadius(), 1.6 * port.innerRadius(), proud}),
                                     mockup_from_ring * translation({0, 0, -0.5 * proud - 1e-4}))});
  out.push_back({"ring", "retroreflective_tape",
                 render::transformed(render::makeAnnulus(port.innerRadius(), port.outerRadius(), 256),
                                     mockup_from_ring * translation({0, 0, 1e-4}))});
  for (int i = 0; i < 3; ++i) {
    const auto c = port.markerCorners(i);
    render::TriangleMesh quad;
    for (const auto& p : c) quad.positions.push_back((mockup_from_ring * (p + Eigen::Vector3d(0, 0, 1e-4))).cast<float>());
    quad.normals.assign(4, (mockup_from_ring.linear() * Eigen::Vector3d::UnitZ()).cast<float>());
    quad.triangles = {{0, 1, 2}, {0, 2, 3}};
    out.push_back({"marker_" + std::to_string(i), "retroreflective_tape", quad});
  }
  return out;
}

bool isPortNode(const std::string& node) { return node == "port_body" || node == "ring" || node.rfind("marker_", 0) == 0; }

}  // namespace leo::sim
