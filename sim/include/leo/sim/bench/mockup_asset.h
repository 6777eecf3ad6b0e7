#pragma once
// The generated satellite mock-up: a bus wrapped in crinkled Mylar (multi-layer insulation), made
// from a seed so every trial sees the same creases (the bench's epoxy backing keeps the real foil's
// pattern fixed), plus the aluminium bracket to the UR5e flange. The front face carries real
// displaced facets, flat-shaded so each facet glints on its own as crinkled foil does.
// Frame: origin at the front-face centre, z out of the face (the bench's mock-up frame).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "leo/render/assets/gltf_mesh.h"
#include "leo/sim/bench/docking_port.h"

#include <Eigen/Geometry>

namespace leo::sim {

struct MylarMockupOptions {
  Eigen::Vector3d bus_size_m{0.5, 0.5, 0.3};
  int front_cells = 96;            // facets per side of the front face
  int creases = 40;                // fold lines across the front face
  double crease_depth_m = 1.5e-3;  // largest fold height
  double crease_width_min_m = 4e-3, crease_width_max_m = 30e-3;
  double port_clearance_m = 0.14;  // flat disc under the port (the port body covers it)
  std::uint64_t seed = 7;
  // The port it carries: leosim assets reads these from the bench scene, so the asset's ring is the
  // one the ground truth describes (a scenario checks that when it loads the asset).
  DockingPortGeometry port;
  Eigen::Isometry3d mockup_from_ring = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.005));
  void check() const;
};

// Primitives named bus_front (with uvs over the face), bus_sides, bus_back, bracket with materials
// mylar / aluminium, then the port's (makeDockingPortPrimitives).
std::vector<render::GltfPrimitive> makeMylarMockup(const MylarMockupOptions& options);

}  // namespace leo::sim
