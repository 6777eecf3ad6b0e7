#pragma once
// The bench as a render scene: the black room and optical table (static), the mock-up with its
// port, ring and markers (the "mockup" group, moved by the arm), and the lights. Geometry is
// procedural from the bench's numbers (the ring and markers from DockingPortGeometry, the one
// source the ground truth also reads) until the glTF assets replace the room and the mock-up.
#include <optional>
#include <string>
#include <vector>

#include "leo/render/scene_description.h"
#include <filesystem>
#include <map>
#include <memory>

#include "leo/render/assets/gltf_mesh.h"
#include "leo/render/frame.h"
#include "leo/render/scene.h"
#include "leo/sim/bench/bench_geometry.h"

namespace leo::sim {

// Object ids in the object-id AOV: the ring and marker masks come from these.
enum ObjectId : std::uint32_t {
  kBackground = 0,
  kRoom = 1,
  kTable = 2,
  kMockupBody = 3,
  kPortBody = 4,
  kRing = 5,
  kMarkers = 6,
  kRobot = 7,
  kLampHousing = 8
};

struct NamedPanel {
  std::string name;
  render::PanelDesc panel;  // its emission as the config stated it
};

struct BenchLighting {
  std::optional<render::SunDesc> sun;  // absent when disabled
  std::vector<NamedPanel> earthshine;
  std::optional<render::SpotDesc> colocated;
  Eigen::Vector3d colocated_offset_from_cam_m = Eigen::Vector3d::Zero();  // as stated: it moves with the camera
  Eigen::Vector3d work_area_world = Eigen::Vector3d(0.6, 0.0, 0.35);
};

// A mock-up node's object id: ring, port_body and marker_* are the port's parts, the rest is the bus.
std::uint32_t mockupObjectId(const std::string& node);

// The bench's materials, by the names a mock-up asset's materials are mapped to.
const std::vector<std::string>& benchMaterialNames();

// "Physical augmentation" (seed paper): a textured panel material stuck on the mock-up, either as
// three square patches around the port (between the markers) or in place of the Mylar foil.
struct Augmentation {
  enum class Placement { kNone, kAroundPort, kReplaceMylar };
  static constexpr const char* kNoPanel = "none";                  // the panel's name when none is worn
  static constexpr const char* kDefaultPlacement = "around_port";  // where a panel goes unless told
  Placement placement = Placement::kNone;
  std::string panel;  // its name in mockup.augmentation.panels
  render::MaterialDesc material;
  double patch_size_m = 0.08;                                        // side of each square patch
  double patch_radius_m = 0.19;                                      // patch centres from the ring centre
  std::vector<std::pair<std::string, render::MaterialDesc>> panels;  // every panel the scene describes, in its order
  std::string placementName() const;                                 // around_port, replace_mylar (none when nothing is worn)
  // Chooses one of `panels` (or "none"); callers check the name against `panels` first (with the
  // config's location), so an unknown one is a programming error (std::invalid_argument).
  void choose(const std::string& name, Placement where);
};

struct MockupLook {
  Eigen::Vector3d bus_size_m{0.5, 0.5, 0.3};  // front face width × height, depth behind it
  // A user's (or a generated) glTF mock-up instead of the box: its meshes in the mock-up frame
  // (origin at the front-face centre, z out of the face), each glTF material mapped to a bench
  // material. Unless the model has its own port (nodes ring, port_body, marker_*: checked against
  // DockingPortGeometry when the scenario loads), the port is added from mockup_from_ring.
  std::filesystem::path model_file;
  std::shared_ptr<const std::vector<render::GltfPrimitive>> model;
  std::map<std::string, std::string> model_materials;         // glTF material name → bench material name
  double mylar_roughness_u = 0.06, mylar_roughness_v = 0.12;  // crinkled MLI, anisotropic
  double wall_albedo = 0.04;                                  // black lab paint
  double port_body_albedo = 0.08;
  bool render_robot = true;    // the UR5e's links (they shadow and reflect)
  double robot_albedo = 0.55;  // UR grey-white paint
  Augmentation augmentation;
};

render::SceneDescription buildBenchScene(const BenchGeometry& bench, const BenchLighting& lighting, const MockupLook& look);

// Reads every texture the scene's panels name, worn or not, as the renderer will: a corrupt or
// truncated image is an InputError naming it before any work, not a failure (or, worse, a frame of
// zeros) later. Not part of loading a scenario, which `leosim events` does without the renderer.
void checkBenchTextures(const MockupLook& look);

// Where every moving group is for joint angles q: the mock-up and the UR5e's six links.
render::GroupPoses benchGroupPoses(const BenchGeometry& bench, const Joints& q, bool robot_rendered = true);

// The mock-up (bus, port, ring, markers) in a rendered frame's object ids: the APS region of interest.
std::vector<std::uint8_t> mockupMask(const render::Frame& frame);
// The navigational ring alone: the region the detector needs, for the APS's saturation there.
std::vector<std::uint8_t> ringMask(const render::Frame& frame);
// Adds the ring, markers and mock-up masks (from the object ids) to a rendered frame.
void addBenchMasks(render::Frame& frame);

// How long after t the motion AOV looks: short enough that the pose changes linearly.
constexpr double kMotionAovDtS = 1e-3;

}  // namespace leo::sim
