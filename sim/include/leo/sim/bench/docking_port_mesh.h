#pragma once
// The docking port as meshes in the mock-up frame: the body standing proud of the face, the
// navigational ring (an annulus) and the three markers, all from DockingPortGeometry. The procedural
// bench and the asset generator both build the port here, so a generated .glb carries exactly the
// port the ground truth describes.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "leo/render/assets/gltf_mesh.h"
#include "leo/sim/bench/docking_port.h"

namespace leo::sim {

// Nodes "port_body" (material port_body), "ring" and "marker_0".."marker_2" (retroreflective_tape).
std::vector<render::GltfPrimitive> makeDockingPortPrimitives(const DockingPortGeometry& port, const Eigen::Isometry3d& mockup_from_ring);

// Whether a mock-up node is part of the port, by the names above.
bool isPortNode(const std::string& node);

}  // namespace leo::sim
