#include "leo/render/scene_description.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace leo::render {

TriangleMesh makeRectangle(double w, double h) {
  TriangleMesh m;
  const float x = static_cast<float>(0.5 * w), y = static_cast<float>(0.5 * h);
  m.positions = {{-x, -y, 0}, {x, -y, 0}, {x, y, 0}, {-x, y, 0}};
  m.normals.assign(4, Eigen::Vector3f::UnitZ());
  // Image convention: u along +x, v down the face (along -y), so a texture reads upright.
  m.uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  m.tangents.assign(4, Eigen::Vector4f(1, 0, 0, 1));  // bitangent = z × x = +y: image up, as glTF has it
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
    box.uvs.insert(box.uvs.end(), face.uvs.begin(), face.uvs.end());
    box.tangents.insert(box.tangents.end(), face.tangents.begin(), face.tangents.end());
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
  for (auto& tangent : out.tangents) tangent.head<3>() = (tf.linear() * tangent.head<3>()).normalized();
  return out;
}

void computeTangents(TriangleMesh& mesh) {
  if (mesh.uvs.size() != mesh.positions.size()) throw std::invalid_argument("computeTangents needs one uv per vertex");
  std::vector<Eigen::Vector3d> tan(mesh.positions.size(), Eigen::Vector3d::Zero()), bit(mesh.positions.size(), Eigen::Vector3d::Zero());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d p0 = mesh.positions[t[0]].cast<double>(), e1 = mesh.positions[t[1]].cast<double>() - p0,
                          e2 = mesh.positions[t[2]].cast<double>() - p0;
    const Eigen::Vector2d w0 = mesh.uvs[t[0]].cast<double>(), d1 = mesh.uvs[t[1]].cast<double>() - w0,
                          d2 = mesh.uvs[t[2]].cast<double>() - w0;
    const double det = d1.x() * d2.y() - d2.x() * d1.y();
    if (std::abs(det) < 1e-20) continue;  // degenerate mapping: this triangle has no ∂p/∂u
    // ∂p/∂u and ∂p/∂v scaled by the triangle's doubled area, so larger triangles weigh more.
    const double area = e1.cross(e2).norm();
    const Eigen::Vector3d dpdu = (d2.y() * e1 - d1.y() * e2) / det, dpdv = (d1.x() * e2 - d2.x() * e1) / det;
    for (int k = 0; k < 3; ++k) {
      tan[t[static_cast<size_t>(k)]] += area * dpdu.normalized();
      bit[t[static_cast<size_t>(k)]] += area * dpdv.normalized();
    }
  }
  mesh.tangents.assign(mesh.positions.size(), Eigen::Vector4f(1, 0, 0, 1));
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3d n =
        mesh.normals.size() == mesh.positions.size() ? Eigen::Vector3d(mesh.normals[i].cast<double>()) : Eigen::Vector3d::Zero();
    Eigen::Vector3d t = tan[i];
    if (n.squaredNorm() > 0) t -= n * n.dot(t);
    if (t.squaredNorm() < 1e-30) continue;
    t.normalize();
    // glTF's bitangent (w · n × t) points up the image, i.e. along -∂p/∂v.
    const double w = n.squaredNorm() > 0 && n.cross(t).dot(-bit[i]) < 0.0 ? -1.0 : 1.0;
    mesh.tangents[i] << t.cast<float>(), static_cast<float>(w);
  }
}

}  // namespace leo::render
