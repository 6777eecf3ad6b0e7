#include "leo/sim/bench/mockup_asset.h"

#include "leo/sim/bench/docking_port_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "leo/core/error.h"
#include "leo/core/rng.h"
#include "leo/render/scene_description.h"

namespace leo::sim {
namespace {

render::TriangleMesh translated(render::TriangleMesh m, const Eigen::Vector3f& t) {
  for (auto& p : m.positions) p += t;
  return m;
}

render::TriangleMesh merged(const std::vector<render::TriangleMesh>& parts) {
  render::TriangleMesh out;
  for (const auto& m : parts) {
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    out.positions.insert(out.positions.end(), m.positions.begin(), m.positions.end());
    out.normals.insert(out.normals.end(), m.normals.begin(), m.normals.end());
    out.uvs.insert(out.uvs.end(), m.uvs.begin(), m.uvs.end());
    for (const auto& t : m.triangles) out.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return out;
}

}  // namespace

void MylarMockupOptions::check() const {
  if ((bus_size_m.array() <= 0.0).any())
    throw OptionError("bus_size_m", "three sizes > 0", fmt::format("{} {} {}", bus_size_m.x(), bus_size_m.y(), bus_size_m.z()));
  if (front_cells < 2 || front_cells > 2000) throw OptionError("front_cells", "an integer in 2..2000", std::to_string(front_cells));
  if (creases < 0) throw OptionError("creases", "an integer >= 0", std::to_string(creases));
  if (!(crease_depth_m >= 0.0 && crease_depth_m < 0.01))
    throw OptionError("crease_depth_m", "a number in [0, 0.01)", fmt::format("{}", crease_depth_m));
  if (!(crease_width_min_m > 0.0 && crease_width_max_m >= crease_width_min_m))
    throw OptionError("crease_width_max_m", "widths with 0 < min <= max", fmt::format("{}", crease_width_max_m));
  port.check();
}

std::vector<render::GltfPrimitive> makeMylarMockup(const MylarMockupOptions& o) {
  o.check();
  const double w = o.bus_size_m.x(), h = o.bus_size_m.y(), depth = o.bus_size_m.z();
  // Creases: straight folds with a tent profile, random position, direction, width and sign.
  struct Crease {
    Eigen::Vector2d point, normal;
    double width, height;
  };
  std::vector<Crease> creases;
  for (int k = 0; k < o.creases; ++k) {
    RandomSequence rng(o.seed, RngStream::kAssets, 1, static_cast<std::uint64_t>(k));
    const double a = rng.uniform(0.0, M_PI);
    creases.push_back({{rng.uniform(-0.5 * w, 0.5 * w), rng.uniform(-0.5 * h, 0.5 * h)},
                       {std::cos(a), std::sin(a)},
                       rng.uniform(o.crease_width_min_m, o.crease_width_max_m),
                       rng.uniform(-1.0, 1.0) * o.crease_depth_m});
  }
  const int n = o.front_cells;
  render::TriangleMesh front;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2d q(-0.5 * w + w * i / n, -0.5 * h + h * j / n);
      double z = 0.0;
      for (const auto& c : creases) z += c.height * std::max(0.0, 1.0 - std::abs((q - c.point).dot(c.normal)) / c.width);
      // The folds fade out towards the edges (the foil is taped around them) and under the port.
      const double edge = std::min({q.x() + 0.5 * w, 0.5 * w - q.x(), q.y() + 0.5 * h, 0.5 * h - q.y()});
      z *= std::clamp(edge / 0.02, 0.0, 1.0) * std::clamp((q.norm() - o.port_clearance_m) / 0.02, 0.0, 1.0);
      front.positions.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                   static_cast<float>(std::clamp(z, -2.0 * o.crease_depth_m, 2.0 * o.crease_depth_m)));
      // The face as one texture, upright seen from the front (augmentation panels that replace the foil).
      front.uvs.emplace_back(static_cast<float>(i) / static_cast<float>(n), static_cast<float>(n - j) / static_cast<float>(n));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto v = static_cast<std::uint32_t>(j * (n + 1) + i), up = v + static_cast<std::uint32_t>(n + 1);
      front.triangles.push_back({v, v + 1, up + 1});
      front.triangles.push_back({v, up + 1, up});
    }
  // front.normals stays empty: flat facets.

  // Sides and back: the rest of the box, smooth.
  const render::TriangleMesh box = translated(render::makeBox(o.bus_size_m), {0.0f, 0.0f, static_cast<float>(-0.5 * depth)});
  render::TriangleMesh sides, back;
  for (const auto& t : box.triangles) {
    const Eigen::Vector3f c = (box.positions[t[0]] + box.positions[t[1]] + box.positions[t[2]]) / 3.0f;
    if (std::abs(c.z()) < 1e-6f) continue;  // the flat front, replaced by the crinkled one
    render::TriangleMesh& target = std::abs(c.z() + static_cast<float>(depth)) < 1e-6f ? back : sides;
    render::TriangleMesh tri;
    for (auto idx : t) {
      tri.positions.push_back(box.positions[idx]);
      if (!box.normals.empty()) tri.normals.push_back(box.normals[idx]);
      if (!box.uvs.empty()) tri.uvs.push_back(box.uvs[idx]);
    }
    tri.triangles = {{0, 1, 2}};
    target = merged({target, tri});
  }
  const render::TriangleMesh bracket = translated(render::makeBox({0.12, 0.12, 0.08}), {0.0f, 0.0f, static_cast<float>(-depth - 0.04)});
  std::vector<render::GltfPrimitive> out{
      {"bus_front", "mylar", front}, {"bus_sides", "mylar", sides}, {"bus_back", "aluminium", back}, {"bracket", "aluminium", bracket}};
  for (auto& p : makeDockingPortPrimitives(o.port, o.mockup_from_ring)) out.push_back(std::move(p));
  return out;
}

}  // namespace leo::sim
