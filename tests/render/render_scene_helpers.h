#pragma once
// Small analytic scenes for the renderer's physics tests.
#include "leo/render/path_tracer.h"
#include "leo/render/scene.h"

namespace leo::render::testing {

inline MaterialDesc lambert(double albedo) {
  MaterialDesc m;
  m.kind = MaterialDesc::Kind::kLambertian;
  m.albedo = Rgb::Constant(albedo);
  return m;
}

inline Eigen::Isometry3d poseAt(const Eigen::Vector3d& t, const Eigen::Matrix3d& r = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.linear() = r;
  x.translation() = t;
  return x;
}

// The mean of n independent path estimates along one ray.
inline Rgb meanRadiance(const SceneInstant& scene, const Eigen::Vector3d& o, const Eigen::Vector3d& d, int n, RenderOptions options = {}) {
  Rgb sum = Rgb::Zero();
  for (int i = 0; i < n; ++i) sum += tracePath(scene, o, d, options, 0, static_cast<std::uint64_t>(i));
  return sum / n;
}

// A sunlit floor, a conductor box and a retroreflective ring on it (group "mockup"), and a panel.
inline SceneDescription smallBench() {
  SceneDescription d;
  d.materials.push_back(lambert(0.4));
  MaterialDesc al;
  al.kind = MaterialDesc::Kind::kConductor;
  al.roughness_u = 0.05, al.roughness_v = 0.2;
  d.materials.push_back(al);
  MaterialDesc retro;
  retro.kind = MaterialDesc::Kind::kRetroreflector;
  d.materials.push_back(retro);
  d.shapes.push_back({"floor", transformed(makeRectangle(4, 4), poseAt({0, 0, -0.3})), 0, 1, ""});
  d.shapes.push_back({"box", makeBox({0.3, 0.3, 0.2}), 1, 2, "mockup"});
  d.shapes.push_back({"ring", transformed(makeAnnulus(0.05, 0.06, 64), poseAt({0, 0, 0.101})), 2, 3, "mockup"});
  SunDesc sun;
  sun.direction_to_sun_world = Eigen::Vector3d(0.3, -0.2, 1.0);
  d.suns.push_back(sun);
  PanelDesc panel;
  panel.world_from_light = poseAt({0.5, 0.5, 1.0}, Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix());
  panel.emission = PanelEmission::luminance(3000);
  d.panels.push_back(panel);
  return d;
}

// A 48 × 36 crop of the DAVIS with its 4.5 mm lens, and a camera above the scene looking down.
inline CameraModel smallCamera() {
  CameraIntrinsics ci = davis346WithLens("4.5mm");
  ci.width_px = 48, ci.height_px = 36;
  return CameraModel(ci);
}
inline Eigen::Isometry3d lookingDown(double height_m) {
  return poseAt({0, 0, height_m}, Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix());
}

}  // namespace leo::render::testing
