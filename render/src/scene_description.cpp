#include "leo/render/scene_description.h"

#include <Eigen/Geometry>
#include <cmath>

namespace leo::render {

TriangleMesh makeRectangle(double w, double h) {
  TriangleMesh m;
  const float x = static_cast<float>(0.5 * w), y = static_cast<float>(0.5 * h);
  m.positions = {{-x, -y, 0}, {x, -y, 0}, {x, y, 0}, {-x, y, 0}};
  m.normals.assign(4, Eigen::Vector3f::UnitZ());
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TriangleMesh makeBox(const Eigen::Vector3d& size) {
  TriangleMesh box;
  const Eigen::Vector3d h = 0.5 * size;
  // Six faces as rectangles turned outwards.
  const std::array<std::pair<Eigen::Matrix3d, double>, 6> faces = [&] {
    std::array<std::pair<Eigen::Matrix3d, double>, 6> f;
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    f[0] = {I, h.z()};
    f[1] = {Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix(), h.z()};
    f[2] = {Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix(), h.x()};
    f[3] = {Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix(), h.x()};
    f[4] = {Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(), h.y()};
    f[5] = {Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(), h.y()};
    return f;
  }();
  for (const auto& [R, offset] : faces) {
    // Face extents along the rotated x and y axes.
    const Eigen::Vector3d ax = (R * Eigen::Vector3d::UnitX()).cwiseAbs(), ay = (R * Eigen::Vector3d::UnitY()).cwiseAbs();
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = R;
    t.translation() = R * Eigen::Vector3d(0, 0, offset);
    const TriangleMesh face = transformed(makeRectangle(ax.dot(size), ay.dot(size)), t);
    const auto base = static_cast<std::uint32_t>(box.positions.size());
    box.positions.insert(box.positions.end(), face.positions.begin(), face.positions.end());
    box.normals.insert(box.normals.end(), face.normals.begin(), face.normals.end());
    for (auto tri : face.triangles) box.triangles.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
  }
  return box;
}

TriangleMesh makeAnnulus(double r0, double r1, int segments) {
  TriangleMesh m;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    for (double r : {r0, r1}) m.positions.emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)), 0.0f);
  }
  m.normals.assign(m.positions.size(), Eigen::Vector3f::UnitZ());
  for (int i = 0; i < segments; ++i) {
    const auto a = static_cast<std::uint32_t>(2 * i), b = static_cast<std::uint32_t>(2 * ((i + 1) % segments));
    m.triangles.push_back({a, a + 1, b + 1});
    m.triangles.push_back({a, b + 1, b});
  }
  return m;
}

TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Isometry3d& t) {
  TriangleMesh out = mesh;
  const Eigen::Isometry3f tf = t.cast<float>();
  for (auto& p : out.positions) p = tf * p;
  for (auto& n : out.normals) n = (tf.linear() * n).normalized();
  return out;
}

}  // namespace leo::render
