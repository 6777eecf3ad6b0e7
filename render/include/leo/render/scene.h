#pragma once
// The built scene: Embree geometry for every rigid group (committed once), materials and lights.
// Moving groups are Embree instances: one instant of the scene (SceneInstant) is a tiny top-level
// scene of instances with the groups' poses, so a new robot pose never rebuilds a mesh BVH.
#include <embree3/rtcore.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "leo/render/scene_description.h"
#include "leo/render/textures/texture_library.h"

namespace leo::render {

struct SurfaceHit {
  Eigen::Vector3d p;                                  // world
  Eigen::Vector3d ng;                                 // geometric normal, world, unit, facing the incoming ray
  Eigen::Vector3d ns;                                 // shading normal, world, unit, same side as ng
  double t;                                           // ray parameter (m for unit directions)
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();       // texture coordinates (zero when the mesh has none)
  Eigen::Vector3d tangent = Eigen::Vector3d::Zero();  // world, along +u; zero when the mesh has none
  Rgb tint = Rgb::Ones();                             // the albedo texture's factor on the material's reflectance
  int shape = -1;                                     // index into the description's shapes, or -1 for a light
  int light = -1;                                     // index into Scene::lights() for emitter hits
  int instance = -1;                                  // the group instance that was hit
};

using GroupPoses = std::map<std::string, Eigen::Isometry3d>;  // world_from_group; missing = identity

class SceneInstant;

// Embree's ray from o along unit d up to t_max (infinite: no bound), at `time` in an open shutter.
RTCRayHit embreeRay(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max, double time);

// Every ray a SceneInstant traced, for the benchmark that replays exactly the path tracer's rays
// through raw Embree. Recording is for single-threaded use only.
struct RayLog {
  std::vector<Eigen::Vector3f> origins, directions;
  std::vector<float> t_max, time;
  std::vector<std::uint8_t> shadow;  // 1: an occlusion query, 0: a closest-hit query
};

class Scene {
 public:
  explicit Scene(SceneDescription description);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  const SceneDescription& description() const { return desc_; }
  const std::vector<std::unique_ptr<Light>>& lights() const { return lights_; }
  const std::vector<double>& lightSelectionPmf() const { return light_pmf_; }
  const Material& material(int shape) const { return *materials_[static_cast<size_t>(desc_.shapes[static_cast<size_t>(shape)].material)]; }
  double radius() const { return radius_; }  // bounds the scene, for the sun's power
  std::vector<std::string> groups() const;

  std::unique_ptr<SceneInstant> at(const GroupPoses& world_from_group) const;
  // An instant that also knows where every group is dt_s later, for the screen-space motion AOV.
  std::unique_ptr<SceneInstant> at(const GroupPoses& world_from_group, const GroupPoses& world_from_group_later, double dt_s) const;
  // An open shutter: every group moves from its pose at `open` to its pose at `close` (translation
  // linear, rotation by slerp) over shutter_s, and rays carry a time in [0, 1] across it (Embree
  // motion blur), so one rendered frame is the exposure's time average. The motion AOV uses the same
  // two poses.
  std::unique_ptr<SceneInstant> during(const GroupPoses& open, const GroupPoses& close, double shutter_s) const;
  const TextureLibrary& textures() const { return textures_; }

 private:
  friend class SceneInstant;
  struct Group {
    RTCScene scene = nullptr;
    std::vector<int> geometry_to_shape;  // geomID → shape index, or -(light + 2) for emitters
    Eigen::AlignedBox3d local_bounds;    // of its vertices, in the group's frame (empty: no geometry)
  };
  SceneDescription desc_;
  RTCDevice device_ = nullptr;
  int packet_width_ = 1;  // the widest ray packet the CPU traces natively (embree/ray_packets.h)
  std::vector<std::string> group_names_;
  std::vector<Group> groups_;
  std::vector<std::unique_ptr<Material>> materials_;
  struct MaterialTextures {
    int albedo = -1, normal = -1;  // TextureLibrary ids
    double uv_scale = 1.0, normal_scale = 1.0;
  };
  std::vector<MaterialTextures> material_textures_;
  TextureLibrary textures_;
  std::vector<std::unique_ptr<Light>> lights_;
  std::vector<double> light_pmf_;
  double radius_ = 1.0;
};

class SceneInstant {
 public:
  SceneInstant(const Scene& scene, const GroupPoses& poses);
  // With a shutter: poses at its opening and closing (see Scene::during).
  SceneInstant(const Scene& scene, const GroupPoses& open, const GroupPoses& close, double shutter_s);
  ~SceneInstant();
  SceneInstant(const SceneInstant&) = delete;
  SceneInstant& operator=(const SceneInstant&) = delete;

  const Scene& scene() const { return scene_; }
  // time: where in the open shutter the ray is, in [0, 1] (ignored without a shutter).
  std::optional<SurfaceHit> intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
                                      double time = 0.0) const;
  // Many rays (embreeRay) traced together: by default in packets of consecutive rays, so keep
  // neighbours alike (nearby origins, similar directions); with `coherent`, inside one shared
  // frustum, 4× faster for a tile's camera rays. Coherent only for rays that leave one point in
  // nearly one direction: a tile's shadow rays to one panel took minutes that way. An occluded ray
  // comes back with tfar = -inf.
  void intersect(RTCRayHit* rays, std::size_t n, bool coherent) const;
  void occluded(RTCRay* rays, std::size_t n, bool coherent) const;
  // The surface a traced ray (origin o, unit direction d, at `time`) hit; nullopt where it hit nothing.
  std::optional<SurfaceHit> surfaceHit(const RTCRayHit& traced, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double time) const;
  bool hasShutter() const { return shutter_; }
  bool hasMotion() const { return dt_s_ > 0.0; }
  double motionDtS() const { return dt_s_; }
  // Where the surface point of a hit is dt_s later, carried by its group (the point itself without motion).
  Eigen::Vector3d pointLater(const SurfaceHit& hit) const;
  void setMotion(const GroupPoses& world_from_group_later, double dt_s);
  // The groups (Scene::groups() order): the box of each one's vertices in its own frame, and where
  // it is at the shutter's opening and closing (the same without a shutter).
  size_t groupCount() const { return world_from_instance_.size(); }
  const Eigen::AlignedBox3d& groupLocalBounds(size_t group) const { return scene_.groups_[group].local_bounds; }
  const Eigen::Isometry3d& groupPoseOpen(size_t group) const { return world_from_instance_[group]; }
  const Eigen::Isometry3d& groupPoseClose(size_t group) const {
    return shutter_ ? world_from_instance_close_[group] : world_from_instance_[group];
  }
  // Raw rtcIntersect1 / rtcOccluded1 over logged rays (for the benchmark's ratio): number of hits
  // or occlusions.
  std::size_t rawTrace(const RayLog& rays) const;
  // While set, every intersect and occluded call appends its ray (nullptr: stop).
  void recordRays(RayLog* log) const { ray_log_ = log; }

 private:
  void build(const GroupPoses& open, const GroupPoses* close);
  Eigen::Isometry3d worldFromInstance(size_t instance, double time) const;

  const Scene& scene_;
  RTCScene top_ = nullptr;
  bool shutter_ = false;
  std::vector<Eigen::Isometry3d> world_from_instance_, world_from_instance_close_;
  std::vector<Eigen::Isometry3d> later_from_now_;  // per instance: world_later_from_group · group_from_world
  double dt_s_ = 0.0;
  mutable RayLog* ray_log_ = nullptr;
};

}  // namespace leo::render
