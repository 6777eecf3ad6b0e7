#pragma once
// The `camera:`, `robot:` and `mockup.port` sections' keys over a scenario's fields, each as its
// options struct declares them (leo/core/option_archive.h). Fields are references, so that the
// scenario's own defaults are the only ones. Transforms (`world_from_cam`, `world_from_base`, ...)
// are read beside them, as the Transforms section of configs/README.md describes.
#include <fmt/format.h>

#include <cmath>
#include <string>

#include "leo/core/error.h"
#include "leo/render/camera_model.h"
#include "leo/sim/robot/ur5e.h"
#include "leo/core/angle.h"

namespace leo::sim {

// `lens` picks a preset first; the intrinsics' keys then override it.
struct CameraKeys {
  std::string& lens;
  render::CameraIntrinsics& intrinsics;
  template <class Archive>
  void visit(Archive& a) {
    a("lens", lens, "DAVIS 346 lens preset: `4.5mm`, `6mm`, `12mm` (sets focal length and f-number)");
    a.inlined(intrinsics);
  }
};

struct RobotKeys {
  Joints& home_q;
  Ur5eLimits& limits;
  bool& render;
  double& albedo;
  template <class Archive>
  void visit(Archive& a) {
    a.scaled("home_joints_deg", home_q, kRadiansPerDegree,
             "IK picks the solution nearest this for the first pose, then nearest the previous one");
    a.section("limits", limits, "the UR5e's joint limits");
    a("render", render, "draw the UR5e's links (boxes along the DH chain, placed by forward kinematics)");
    a("albedo", albedo, "their paint");
  }
  void check() const {
    if (!(albedo >= 0.0 && albedo <= 1.0)) throw OptionError("albedo", "a number in [0, 1]", fmt::format("{}", albedo));
  }
};

// `mockup.look`'s numbers (its `model` and `materials` name files and materials, read beside them).
struct LookKeys {
  Eigen::Vector3d& bus_size_m;
  double& mylar_roughness_u;
  double& mylar_roughness_v;
  double& port_body_albedo;
  template <class Archive>
  void visit(Archive& a) {
    a("bus_size_m", bus_size_m, "the box mock-up: face width × height, depth");
    a("mylar_roughness_u", mylar_roughness_u, "anisotropic GGX roughness of the box's Mylar, along u");
    a("mylar_roughness_v", mylar_roughness_v, "... and along v");
    a("port_body_albedo", port_body_albedo, "the port's body");
  }
  void check() const {
    if ((bus_size_m.array() <= 0.0).any())
      throw OptionError("bus_size_m", "three sizes > 0", fmt::format("[{}, {}, {}]", bus_size_m.x(), bus_size_m.y(), bus_size_m.z()));
  }
};

struct RoomKeys {
  double& wall_albedo;
  template <class Archive>
  void visit(Archive& a) {
    a("wall_albedo", wall_albedo, "the room's black lab paint");
  }
  void check() const {
    if (!(wall_albedo >= 0.0 && wall_albedo <= 1.0)) throw OptionError("wall_albedo", "a number in [0, 1]", fmt::format("{}", wall_albedo));
  }
};

}  // namespace leo::sim
