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
inline Rgb meanRadiance(const SceneInstant& scene, const Eigen::Vector3d& o, const Eigen::Vector3d& d, int n,
                        RenderOptions options = {}) {
  Rgb sum = Rgb::Zero();
  for (int i = 0; i < n; ++i) sum += tracePath(scene, o, d, options, 0, static_cast<std::uint64_t>(i));
  return sum / n;
}

}  // namespace leo::render::testing
