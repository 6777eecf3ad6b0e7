#include "leo/render/scene.h"

#include "embree/ray_packets.h"
#include "leo/render/sampling.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace leo::render {
namespace {

// Embree calls this from C; it must not throw. An Embree error is an internal failure, reported
// and then caught by the checks on what Embree returns.
void embreeError(void*, RTCError code, const char* message) {
  std::fprintf(stderr, "leosim: Embree error %d: %s\n", static_cast<int>(code), message ? message : "");
}

void attachMesh(RTCDevice device, RTCScene scene, const TriangleMesh& mesh, unsigned geom_id) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    for (int k = 0; k < 3; ++k) v[3 * i + static_cast<size_t>(k)] = mesh.positions[i][k];
  auto* idx = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.triangles.size()));
  for (size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) idx[3 * i + static_cast<size_t>(k)] = mesh.triangles[i][static_cast<size_t>(k)];
  rtcCommitGeometry(g);
  rtcAttachGeometryByID(scene, g, geom_id);
  rtcReleaseGeometry(g);
}

void logRay(RayLog& log, const RTCRay& r, bool shadow) {
  log.origins.emplace_back(r.org_x, r.org_y, r.org_z);
  log.directions.emplace_back(r.dir_x, r.dir_y, r.dir_z);
  log.t_max.push_back(r.tfar);
  log.time.push_back(r.time);
  log.shadow.push_back(shadow ? 1 : 0);
}

}  // namespace

RTCRayHit embreeRay(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max, double time) {
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(o.x()), rh.ray.org_y = static_cast<float>(o.y()), rh.ray.org_z = static_cast<float>(o.z());
  rh.ray.dir_x = static_cast<float>(d.x()), rh.ray.dir_y = static_cast<float>(d.y()), rh.ray.dir_z = static_cast<float>(d.z());
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = std::isfinite(t_max) ? static_cast<float>(t_max) : std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.flags = 0;
  rh.ray.time = static_cast<float>(time);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

Scene::Scene(SceneDescription description) : desc_(std::move(description)) {
  for (const auto& m : desc_.materials) materials_.push_back(createMaterial(m));
  for (const auto& s : desc_.suns) lights_.push_back(createSun(s));
  for (const auto& p : desc_.panels) lights_.push_back(createPanel(p));
  for (const auto& s : desc_.spots) lights_.push_back(createSpot(s));
  for (const auto& m : desc_.materials) {
    MaterialTextures t;
    if (!m.albedo_texture.empty()) t.albedo = textures_.add(m.albedo_texture, m.albedo_texture_srgb);
    if (!m.normal_texture.empty()) t.normal = textures_.add(m.normal_texture, false);
    t.uv_scale = m.uv_scale, t.normal_scale = m.normal_scale;
    material_textures_.push_back(t);
  }
  for (auto& s : desc_.shapes) {
    if (s.material < 0 || static_cast<size_t>(s.material) >= materials_.size())
      throw std::invalid_argument("shape '" + s.name + "' names material " + std::to_string(s.material) + " that does not exist");
    const size_t nv = s.mesh.positions.size();
    if ((!s.mesh.normals.empty() && s.mesh.normals.size() != nv) || (!s.mesh.uvs.empty() && s.mesh.uvs.size() != nv) ||
        (!s.mesh.tangents.empty() && s.mesh.tangents.size() != nv))
      throw std::invalid_argument("shape '" + s.name + "': normals, uvs and tangents must each be empty or one per vertex");
    const MaterialDesc& m = desc_.materials[static_cast<size_t>(s.material)];
    if (m.hasTextures() && s.mesh.uvs.empty())
      throw std::invalid_argument("shape '" + s.name + "' has a textured material ('" + m.name + "') but no texture coordinates");
    // A normal map needs a tangent frame; glTF allows leaving it to the renderer.
    if (!m.normal_texture.empty() && s.mesh.tangents.empty()) computeTangents(s.mesh);
  }

  // Default config: with "threads=N" Embree installs a TBB global_control that would cap the whole
  // process, renderer included, at N threads.
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw std::runtime_error("cannot create an Embree device");
  rtcSetDeviceErrorFunction(device_, embreeError, nullptr);
  packet_width_ = nativePacketWidth(device_);

  group_names_.push_back("");
  for (const auto& s : desc_.shapes)
    if (std::find(group_names_.begin(), group_names_.end(), s.group) == group_names_.end()) group_names_.push_back(s.group);
  groups_.resize(group_names_.size());
  for (auto& g : groups_) g.scene = rtcNewScene(device_);

  Eigen::AlignedBox3d bounds;
  for (size_t i = 0; i < desc_.shapes.size(); ++i) {
    const ShapeDesc& s = desc_.shapes[i];
    const size_t gi = static_cast<size_t>(std::find(group_names_.begin(), group_names_.end(), s.group) - group_names_.begin());
    Group& g = groups_[gi];
    attachMesh(device_, g.scene, s.mesh, static_cast<unsigned>(g.geometry_to_shape.size()));
    g.geometry_to_shape.push_back(static_cast<int>(i));
    for (const auto& p : s.mesh.positions) bounds.extend(p.cast<double>()), g.local_bounds.extend(p.cast<double>());
  }
  // Emitting surfaces (panels, lamp apertures) are static geometry in group "", so BSDF-sampled
  // rays can hit them.
  for (size_t li = 0; li < lights_.size(); ++li) {
    const std::vector<Eigen::Vector3d> polygon = lights_[li]->emitterPolygon();
    if (polygon.empty()) continue;
    TriangleMesh fan;  // convex polygon as a fan
    for (const Eigen::Vector3d& q : polygon) {
      fan.positions.push_back(q.cast<float>());
      bounds.extend(q);
    }
    for (std::uint32_t i = 1; i + 1 < polygon.size(); ++i) fan.triangles.push_back({0, i, i + 1});
    attachMesh(device_, groups_[0].scene, fan, static_cast<unsigned>(groups_[0].geometry_to_shape.size()));
    for (const Eigen::Vector3d& q : polygon) groups_[0].local_bounds.extend(q);
    groups_[0].geometry_to_shape.push_back(-(static_cast<int>(li) + 2));
  }
  for (auto& g : groups_) rtcCommitScene(g.scene);
  radius_ = bounds.isEmpty() ? 1.0 : std::max(1.0, 0.5 * bounds.diagonal().norm() + 2.0);  // moving groups roam

  double total = 0.0;
  for (const auto& l : lights_) total += l->power(radius_);
  for (const auto& l : lights_) light_pmf_.push_back(total > 0.0 ? l->power(radius_) / total : 0.0);
}

Scene::~Scene() {
  for (auto& g : groups_) rtcReleaseScene(g.scene);
  if (device_) rtcReleaseDevice(device_);
}

std::vector<std::string> Scene::groups() const { return group_names_; }

std::unique_ptr<SceneInstant> Scene::at(const GroupPoses& poses) const { return std::make_unique<SceneInstant>(*this, poses); }

std::unique_ptr<SceneInstant> Scene::at(const GroupPoses& poses, const GroupPoses& later, double dt_s) const {
  auto instant = std::make_unique<SceneInstant>(*this, poses);
  instant->setMotion(later, dt_s);
  return instant;
}

std::unique_ptr<SceneInstant> Scene::during(const GroupPoses& open, const GroupPoses& close, double shutter_s) const {
  return std::make_unique<SceneInstant>(*this, open, close, shutter_s);
}

void SceneInstant::setMotion(const GroupPoses& later, double dt_s) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("motion needs dt_s > 0");
  later_from_now_.clear();
  for (size_t gi = 0; gi < scene_.groups_.size(); ++gi) {
    auto it = later.find(scene_.group_names_[gi]);
    const Eigen::Isometry3d world_from_group_later = it == later.end() ? Eigen::Isometry3d::Identity() : it->second;
    later_from_now_.push_back(world_from_group_later * world_from_instance_[gi].inverse());
  }
  dt_s_ = dt_s;
}

Eigen::Vector3d SceneInstant::pointLater(const SurfaceHit& hit) const {
  if (!hasMotion() || hit.instance < 0) return hit.p;
  return later_from_now_[static_cast<size_t>(hit.instance)] * hit.p;
}

SceneInstant::SceneInstant(const Scene& scene, const GroupPoses& poses) : scene_(scene) { build(poses, nullptr); }

SceneInstant::SceneInstant(const Scene& scene, const GroupPoses& open, const GroupPoses& close, double shutter_s) : scene_(scene) {
  if (!(shutter_s > 0.0)) throw std::invalid_argument("a shutter needs shutter_s > 0");
  build(open, &close);
  setMotion(close, shutter_s);
}

namespace {
// `hemisphere`: q and -q are the same rotation, but slerp between two of them takes the short way
// only when they lie on the same side, so the closing pose's quaternion is flipped to the opening's.
RTCQuaternionDecomposition decomposition(const Eigen::Isometry3d& x, const Eigen::Quaterniond& hemisphere) {
  RTCQuaternionDecomposition qd;
  rtcInitQuaternionDecomposition(&qd);
  Eigen::Quaterniond q(x.linear());
  if (q.dot(hemisphere) < 0.0) q.coeffs() = -q.coeffs();
  qd.quaternion_r = static_cast<float>(q.w()), qd.quaternion_i = static_cast<float>(q.x());
  qd.quaternion_j = static_cast<float>(q.y()), qd.quaternion_k = static_cast<float>(q.z());
  qd.translation_x = static_cast<float>(x.translation().x()), qd.translation_y = static_cast<float>(x.translation().y());
  qd.translation_z = static_cast<float>(x.translation().z());
  return qd;
}
}  // namespace

void SceneInstant::build(const GroupPoses& open, const GroupPoses* close) {
  const Scene& scene = scene_;
  auto poseOf = [&](const GroupPoses& poses, size_t gi) {
    auto it = poses.find(scene.group_names_[gi]);
    return it == poses.end() ? Eigen::Isometry3d::Identity() : it->second;
  };
  for (const GroupPoses* poses : {&open, close})
    if (poses)
      for (const auto& [name, pose] : *poses)
        if (std::find(scene.group_names_.begin(), scene.group_names_.end(), name) == scene.group_names_.end())
          throw std::invalid_argument("pose given for group '" + name + "' that the scene does not have");
  shutter_ = close != nullptr;
  top_ = rtcNewScene(scene.device_);
  for (size_t gi = 0; gi < scene.groups_.size(); ++gi) {
    const Eigen::Isometry3d world_from_group = poseOf(open, gi);
    world_from_instance_.push_back(world_from_group);
    RTCGeometry inst = rtcNewGeometry(scene.device_, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst, scene.groups_[gi].scene);
    if (close) {
      // Two time steps, rotation interpolated by slerp (as worldFromInstance does for the normals).
      world_from_instance_close_.push_back(poseOf(*close, gi));
      rtcSetGeometryTimeStepCount(inst, 2);
      const Eigen::Quaterniond q_open(world_from_group.linear());
      const RTCQuaternionDecomposition a = decomposition(world_from_group, q_open),
                                       b = decomposition(world_from_instance_close_.back(), q_open);
      rtcSetGeometryTransformQuaternion(inst, 0, &a);
      rtcSetGeometryTransformQuaternion(inst, 1, &b);
    } else {
      const Eigen::Matrix<float, 3, 4> m = world_from_group.matrix().topRows<3>().cast<float>();
      rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, m.data());
    }
    rtcCommitGeometry(inst);
    rtcAttachGeometryByID(top_, inst, static_cast<unsigned>(gi));
    rtcReleaseGeometry(inst);
  }
  rtcCommitScene(top_);
}

Eigen::Isometry3d SceneInstant::worldFromInstance(size_t gi, double time) const {
  if (!shutter_) return world_from_instance_[gi];
  const Eigen::Isometry3d &a = world_from_instance_[gi], &b = world_from_instance_close_[gi];
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.linear() = Eigen::Quaterniond(a.linear()).slerp(time, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  x.translation() = (1.0 - time) * a.translation() + time * b.translation();
  return x;
}

SceneInstant::~SceneInstant() { rtcReleaseScene(top_); }

std::optional<SurfaceHit> SceneInstant::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max, double time) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh = embreeRay(o, d, t_max, time);
  if (ray_log_) logRay(*ray_log_, rh.ray, false);
  rtcIntersect1(top_, &ctx, &rh);
  return surfaceHit(rh, o, d, time);
}

void SceneInstant::intersect(RTCRayHit* rays, std::size_t n, bool coherent) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  if (ray_log_)
    for (std::size_t i = 0; i < n; ++i) logRay(*ray_log_, rays[i].ray, false);
  if (coherent)
    rtcIntersect1M(top_, &ctx, rays, static_cast<unsigned>(n), sizeof(RTCRayHit));
  else
    intersectInPackets(top_, &ctx, scene_.packet_width_, rays, n);
}

void SceneInstant::occluded(RTCRay* rays, std::size_t n, bool coherent) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  if (ray_log_)
    for (std::size_t i = 0; i < n; ++i) logRay(*ray_log_, rays[i], true);
  if (coherent)
    rtcOccluded1M(top_, &ctx, rays, static_cast<unsigned>(n), sizeof(RTCRay));
  else
    occludedInPackets(top_, &ctx, scene_.packet_width_, rays, n);
}

std::optional<SurfaceHit> SceneInstant::surfaceHit(const RTCRayHit& rh, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                                   double time) const {
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  const unsigned gi = rh.hit.instID[0];
  const Scene::Group& group = scene_.groups_[gi];
  Eigen::Isometry3d blurred;  // only with an open shutter: the pose at the ray's time
  const Eigen::Isometry3d& world_from_group = shutter_ ? (blurred = worldFromInstance(gi, time)) : world_from_instance_[gi];
  SurfaceHit hit;
  hit.instance = static_cast<int>(gi);
  hit.t = rh.ray.tfar;
  // Recompute the point in double from the ray (Embree's float t is precise enough for 1e-6 m).
  hit.p = o + hit.t * d;
  const Eigen::Vector3d ng_local(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  Eigen::Vector3d ng = unit(world_from_group.linear() * ng_local);
  const int code = group.geometry_to_shape[rh.hit.geomID];
  Eigen::Vector3d ns = ng;
  if (code >= 0) {
    hit.shape = code;
    const ShapeDesc& shape = scene_.desc_.shapes[static_cast<size_t>(code)];
    const TriangleMesh& mesh = shape.mesh;
    const auto& tri = mesh.triangles[rh.hit.primID];
    const float u = rh.hit.u, v = rh.hit.v;
    auto lerp = [&](const auto& values) { return (1 - u - v) * values[tri[0]] + u * values[tri[1]] + v * values[tri[2]]; };
    if (!mesh.normals.empty()) {
      const Eigen::Vector3f n = lerp(mesh.normals);
      if (n.squaredNorm() > 0) ns = unit(world_from_group.linear() * n.cast<double>());
    }
    if (!mesh.uvs.empty()) hit.uv = lerp(mesh.uvs).cast<double>();
    double bitangent_sign = 1.0;
    if (!mesh.tangents.empty()) {
      const Eigen::Vector4f t = lerp(mesh.tangents);
      hit.tangent = world_from_group.linear() * t.head<3>().cast<double>();
      bitangent_sign = mesh.tangents[tri[0]].w() < 0.0f ? -1.0 : 1.0;
    }
    const Scene::MaterialTextures& tex = scene_.material_textures_[static_cast<size_t>(shape.material)];
    if (tex.albedo >= 0) hit.tint = scene_.textures_.lookup(tex.albedo, hit.uv * tex.uv_scale).cwiseMax(0.0).cwiseMin(1.0).array();
    if (tex.normal >= 0) {
      // Tangent-space normal: x along the tangent, y along the bitangent, z along the normal.
      const Eigen::Vector3d t_ts = 2.0 * scene_.textures_.lookup(tex.normal, hit.uv * tex.uv_scale) - Eigen::Vector3d::Ones();
      const Eigen::Vector3d T = (hit.tangent - ns * ns.dot(hit.tangent)).normalized(), B = bitangent_sign * ns.cross(T);
      const Eigen::Vector3d mapped = tex.normal_scale * (t_ts.x() * T + t_ts.y() * B) + std::max(0.0, t_ts.z()) * ns;
      if (mapped.squaredNorm() > 1e-12 && T.allFinite()) ns = mapped.normalized();
    }
  } else {
    hit.light = -code - 2;
  }
  // Both normals face the side the ray came from; the shading normal is flipped with the geometric
  // one so a two-sided surface shades consistently.
  if (ng.dot(d) > 0) ng = -ng;
  if (ns.dot(ng) < 0) ns = -ns;
  // A normal map may tilt the shading normal down to the surface; keep it a little above so the
  // shading frame stays on the lit side of the geometry.
  if (constexpr double kMinCos = 0.01; ns.dot(ng) < kMinCos) ns = (ns + (kMinCos - ns.dot(ng)) * ng).normalized();
  hit.ng = ng;
  hit.ns = ns;
  return hit;
}

std::size_t SceneInstant::rawTrace(const RayLog& rays) const {
  std::size_t hits = 0;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  for (size_t i = 0; i < rays.origins.size(); ++i) {
    RTCRayHit rh = embreeRay(rays.origins[i].cast<double>(), rays.directions[i].cast<double>(), rays.t_max[i], rays.time[i]);
    if (rays.shadow[i]) {
      rtcOccluded1(top_, &ctx, &rh.ray);
      hits += rh.ray.tfar < 0.0f;
    } else {
      rtcIntersect1(top_, &ctx, &rh);
      hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    }
  }
  return hits;
}

}  // namespace leo::render
