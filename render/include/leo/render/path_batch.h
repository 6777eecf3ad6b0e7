#pragma once
// Many paths traced together, vertex by vertex (a "wavefront"): every live path's next ray goes to
// Embree in one stream, then every shadow ray the vertices asked for, grouped by light
// (SceneInstant's streams: the camera rays in one shared frustum, the rest in packets of
// neighbours). Each path keeps its own sampler and adds its light in the order a path traced alone
// would, so its estimate does not depend on the others in its batch, but for Embree's own rounding
// inside a packet (about one ray in a million): the renderer makes each batch from its tile alone,
// so a frame is the same for any thread count.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "leo/render/path_estimate.h"
#include "leo/render/path_sampler.h"
#include "leo/render/path_tracer.h"
#include "leo/render/scene.h"
#include "leo/render/static_sample_cache.h"

namespace leo::render {

// What a finished path gives back.
struct PathResult {
  Rgb radiance = Rgb::Zero();
  PathEstimate parts;  // with `split_for_filter` only
  bool still = false;  // with a cache: every ray kept clear of its moving groups
};

class PathBatch {
 public:
  // LightSampling::kEstimated picks among at most this many lights (more: by power).
  static constexpr std::size_t kMaxEstimatedLights = 16;

  // `split_for_filter`: keep the diffuse filter's parts (path_estimate.h) apart.
  PathBatch(const SceneInstant& instant, const RenderOptions& options, const StaticSampleCache* cache, bool split_for_filter);
  ~PathBatch();  // where State is complete
  PathBatch(const PathBatch&) = delete;
  PathBatch& operator=(const PathBatch&) = delete;

  // A path from `origin` along `direction` at shutter time `time`, drawing from `sampler` after
  // the camera's own dimensions. Returns its slot in results(), the order it was added in.
  std::size_t add(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double time, const PathSampler& sampler);
  std::size_t size() const;
  // Traces every path added since the last clear() to its end.
  void run();
  const std::vector<PathResult>& results() const { return results_; }
  std::uint64_t raysTraced() const { return rays_; }
  // Where the sampler of the path in `slot` stopped.
  const PathSampler& sampler(std::size_t slot) const;
  // Forgets the paths and results (the rays count stays), keeping the memory.
  void clear();

 private:
  struct State;
  struct Shadow;
  // One vertex of one path: emission, next-event estimates (queued) and the next ray; false when the path ends.
  bool shade(State& path, const RTCRayHit& traced);
  // The queued shadow rays, grouped by light for the packets; the results back in queue order.
  void traceShadowRaysByLight();

  const SceneInstant& instant_;
  const RenderOptions& options_;
  const StaticSampleCache* cache_;
  bool split_for_filter_;
  bool can_estimate_;
  std::vector<State> paths_;
  std::vector<PathResult> results_;
  std::vector<std::array<double, kMaxEstimatedLights>> estimated_pmfs_;  // per path, with LightSampling::kEstimated
  std::vector<RTCRayHit> rays_out_;
  std::vector<RTCRay> shadow_rays_, sorted_shadow_rays_;
  std::vector<std::uint32_t> light_starts_, sorted_at_;
  std::vector<Shadow> shadows_;
  std::vector<std::uint32_t> live_, next_live_, ended_;
  std::uint64_t rays_ = 0;
};

}  // namespace leo::render
