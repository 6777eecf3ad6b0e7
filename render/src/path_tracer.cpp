#include "leo/render/path_tracer.h"

#include <tbb/blocked_range2d.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <numeric>

#include "leo/core/rng.h"
#include "leo/render/diffuse_filter.h"
#include "leo/render/sampling.h"
#include "leo/render/path_batch.h"

namespace leo::render {

Rgb tracePath(const SceneInstant& instant, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const RenderOptions& options,
              std::uint64_t pixel_index, std::uint64_t sample_index, std::uint64_t* rays_traced, double time) {
  PathSampler sampler(options.sampler, options.seed, pixel_index, sample_index);
  return tracePath(instant, origin, direction, options, sampler, rays_traced, time);
}

Rgb tracePath(const SceneInstant& instant, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const RenderOptions& options,
              PathSampler& sampler, std::uint64_t* rays_traced, double time, const StaticSampleCache* cache, bool* still_path,
              PathEstimate* parts) {
  PathBatch batch(instant, options, cache, parts != nullptr);
  batch.add(origin, direction, time, sampler);
  batch.run();
  const PathResult& r = batch.results().front();
  sampler = batch.sampler(0);
  if (rays_traced) *rays_traced += batch.raysTraced();
  if (still_path) *still_path = r.still;
  if (parts) *parts = r.parts;
  return r.radiance;
}

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Paths traced together: enough for Embree to share the camera rays' traversal (64 to 1024 all
// gave the bench frame 352-358 ms), and a bounded memory per tile at 32 samples a pixel.
constexpr std::size_t kBatchPaths = 256;

// Welford's running mean and variance of a pixel's sample luminances, for the adaptive stop.
struct LuminanceMoments {
  std::uint64_t n = 0;
  double mean = 0.0, m2 = 0.0;
  void add(double y) {
    ++n;
    const double d = y - mean;
    mean += d / static_cast<double>(n);
    m2 += d * (y - mean);
  }
  // Standard error of ln(Y + floor) by the delta method: σ_mean / (mean + floor).
  double logStandardError(double floor) const {
    if (n < 2) return std::numeric_limits<double>::infinity();
    const double var_mean = m2 / static_cast<double>(n - 1) / static_cast<double>(n);
    return std::sqrt(std::max(0.0, var_mean)) / (std::max(0.0, mean) + floor);
  }
};

// The AOVs of pixel i from its centre ray (`traced` from origin along d); returns the diffuse
// filter's key of the surface it lands on (-1: not a diffuse one).
std::int64_t writeAovs(const SceneInstant& instant, const CameraModel& camera, const Eigen::Vector3d& origin, const Eigen::Vector3d& d,
                       const RTCRayHit& traced, const Eigen::Isometry3d& cam_from_world, size_t i, Frame& frame) {
  const auto hit = instant.surfaceHit(traced, origin, d, 0.0);
  if (!hit) return -1;
  frame.depth_m[i] = static_cast<float>((cam_from_world * hit->p).z());
  for (int c = 0; c < 3; ++c) frame.normal[3 * i + static_cast<size_t>(c)] = static_cast<float>(hit->ns[c]);
  frame.object_id[i] = hit->shape >= 0 ? instant.scene().description().shapes[static_cast<size_t>(hit->shape)].object_id : 0;
  if (instant.hasMotion()) {
    // Screen-space velocity: the hit point carried by its group, projected now and dt later.
    const Eigen::Vector3d now_cam = cam_from_world * hit->p, later_cam = cam_from_world * instant.pointLater(*hit);
    if (now_cam.z() > 0.0 && later_cam.z() > 0.0) {
      const Eigen::Vector2d v = (camera.project(later_cam) - camera.project(now_cam)) / instant.motionDtS();
      frame.motion_px_s[2 * i] = static_cast<float>(v.x());
      frame.motion_px_s[2 * i + 1] = static_cast<float>(v.y());
    }
  }
  return hit->shape >= 0 && instant.scene().material(hit->shape).isDiffuse() ? diffuseSurfaceKey(hit->shape, hit->ng) : -1;
}

// After a round that brought every active pixel to `taken` samples: a pixel goes on when the
// largest log standard error in its 3 × 3 neighbourhood is above the target. Returns whether any does.
template <class Accumulators>
bool markNoisyPixels(const Accumulators& acc, int width, int height, const AdaptiveSamplingOptions& o, int taken,
                     std::vector<std::uint8_t>& active) {
  std::vector<float> error(acc.size());
  for (size_t i = 0; i < acc.size(); ++i) error[i] = static_cast<float>(acc[i].moments.logStandardError(o.log_floor_cd_m2));
  bool any = false;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const size_t i = static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x);
      float worst = 0.0f;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int u = x + dx, v = y + dy;
          if (u >= 0 && v >= 0 && u < width && v < height)
            worst = std::max(worst, error[static_cast<size_t>(v) * static_cast<size_t>(width) + static_cast<size_t>(u)]);
        }
      active[i] = acc[i].taken >= taken && acc[i].taken<o.max_samples_per_pixel&& static_cast<double>(worst)> o.target_log_error;
      any = any || active[i];
    }
  return any;
}

// A pixel's film: the sums its samples add to, resolved into the pixel's value at the end.
struct PixelAccumulator {
  Rgb sum = Rgb::Zero();
  // The diffuse filter's share: split samples that landed on the surface the pixel centre sees.
  Rgb incident_sum = Rgb::Zero(), throughput_sum = Rgb::Zero();
  float split = 0.0f;
  LuminanceMoments moments;
  int taken = 0;
};

// A tile's samples of a round, in pixel and then sample order: traced together, then added to
// their pixels in that order.
struct TileSample {
  size_t pixel;
  int sample;
  std::int64_t slot;  // in the batch; -1: taken from the cache
  PathEstimate kept;
};

// Each thread's batch and lists, reused from tile to tile (a tile's own regrew them every time:
// 1 % of the bench frame); a tile leaves them empty.
struct TileScratch {
  PathBatch batch;
  std::vector<TileSample> samples;
  std::vector<Eigen::Vector3d> centre_dirs;
  std::vector<RTCRayHit> centre_rays;
  TileScratch(const SceneInstant& i, const RenderOptions& o, const StaticSampleCache* c, bool f) : batch(i, o, c, f) {}
};

// One frame's rendering: the film, rounds of tiles over it, and the film resolved into the frame.
class FrameRenderer {
 public:
  FrameRenderer(const SceneInstant& instant, const CameraModel& camera, const Eigen::Isometry3d& world_from_cam,
                const RenderOptions& options, StaticSampleCache* cache);
  Frame render();

 private:
  void renderTile(const tbb::blocked_range2d<int>& tile, bool first_round);
  // Every pixel's centre ray, as one stream: the AOVs and the diffuse filter's surface keys.
  void traceCentreRays(const tbb::blocked_range2d<int>& tile, TileScratch& scratch, std::uint64_t& rays);
  // Pixel sampling: queues pixel i's samples up to the round's target (from the cache, or as paths).
  void queuePixelSamples(int x, int y, TileScratch& scratch);
  // Tile integration: traces the batch and adds its samples (and the cached ones queued with them)
  // to their pixels.
  void flush(TileScratch& scratch);
  void addToFilm(const TileSample& t);
  void resolveFilm();

  const SceneInstant& instant_;
  const CameraModel& camera_;
  const RenderOptions& options_;
  StaticSampleCache* cache_;
  Frame frame_;
  int spp_ = 0;
  // Independent samples are stratified over a grid of the fixed count; Sobol' points stratify
  // every power-of-two prefix by themselves, and an adaptive count has no grid to stratify over.
  bool grid_ = false, shutter_ = false, filter_ = false;
  int strata_x_ = 1, strata_y_ = 1;
  std::uint64_t time_stride_ = 1;
  Eigen::Vector3d origin_;
  Eigen::Matrix3d world_from_cam_rot_;
  Eigen::Isometry3d cam_from_world_;
  std::vector<PixelAccumulator> acc_;
  std::vector<std::int64_t> surface_key_;
  std::vector<std::uint8_t> active_;
  std::atomic<std::uint64_t> rays_total_{0};
  int target_ = 0;
  tbb::enumerable_thread_specific<TileScratch> scratches_;
};

FrameRenderer::FrameRenderer(const SceneInstant& instant, const CameraModel& camera, const Eigen::Isometry3d& world_from_cam,
                             const RenderOptions& options, StaticSampleCache* cache)
    : instant_(instant),
      camera_(camera),
      options_(options),
      cache_(cache),
      frame_(camera.width(), camera.height()),
      scratches_(std::cref(instant), std::cref(options), cache, options.diffuse_filter_radius_px > 0) {
  const AdaptiveSamplingOptions& adaptive = options.adaptive;
  spp_ = adaptive.enabled ? adaptive.max_samples_per_pixel : options.samples_per_pixel;
  grid_ = options.sampler == SamplerKind::kIndependent && !adaptive.enabled;
  strata_x_ = grid_ ? std::max(1, static_cast<int>(std::sqrt(static_cast<double>(spp_)))) : 1;
  strata_y_ = grid_ ? (spp_ + strata_x_ - 1) / strata_x_ : 1;
  origin_ = world_from_cam.translation();
  world_from_cam_rot_ = world_from_cam.linear();
  cam_from_world_ = world_from_cam.inverse();
  shutter_ = instant.hasShutter();
  // A stride coprime with spp visits every time stratum once.
  time_stride_ = static_cast<std::uint64_t>(spp_) / 2 + 1;
  while (std::gcd(time_stride_, static_cast<std::uint64_t>(spp_)) != 1) ++time_stride_;
  const size_t n = frame_.luminance.size();
  acc_.resize(n);
  filter_ = options.diffuse_filter_radius_px > 0;
  surface_key_.assign(n, -1);
  active_.assign(n, 1);
  target_ = adaptive.enabled ? adaptive.min_samples_per_pixel : spp_;
}

Frame FrameRenderer::render() {
  // Adaptive sampling goes in rounds over the whole frame, so that whether a pixel goes on depends
  // on its neighbours' noise too: a pixel whose few samples all missed a rare bright path (a glint,
  // the sun seen through a crease) has a variance estimate of zero, but its neighbours caught some.
  // Each round's decisions depend only on the last round's complete results: the frame is the
  // same for any thread count.
  const AdaptiveSamplingOptions& adaptive = options_.adaptive;
  for (bool first_round = true;; first_round = false) {
    auto tile = [&](const tbb::blocked_range2d<int>& t) { renderTile(t, first_round); };
    // The simple partitioner always cuts the frame into the same tiles, whatever the thread count,
    // so every batch holds the same paths (path_batch.h); the auto partitioner's cuts depend on stealing.
    const tbb::blocked_range2d<int> all(0, camera_.height(), 16, 0, camera_.width(), 16);
    if (options_.threads > 0) {
      tbb::task_arena arena(options_.threads);
      arena.execute([&] { tbb::parallel_for(all, tile, tbb::simple_partitioner()); });
    } else {
      tbb::parallel_for(all, tile, tbb::simple_partitioner());
    }
    if (!adaptive.enabled || target_ >= adaptive.max_samples_per_pixel) break;
    if (!markNoisyPixels(acc_, frame_.width, frame_.height, adaptive, target_, active_)) break;
    target_ = std::min(2 * target_, adaptive.max_samples_per_pixel);
  }
  resolveFilm();
  frame_.rays_traced = rays_total_.load();
  return std::move(frame_);
}

void FrameRenderer::renderTile(const tbb::blocked_range2d<int>& tile, bool first_round) {
  std::uint64_t rays = 0;
  TileScratch& scratch = scratches_.local();
  const std::uint64_t batch_rays_before = scratch.batch.raysTraced();  // it counts on across tiles
  if (first_round) traceCentreRays(tile, scratch, rays);
  for (int y = tile.rows().begin(); y < tile.rows().end(); ++y)
    for (int x = tile.cols().begin(); x < tile.cols().end(); ++x)
      if (active_[frame_.index(x, y)]) queuePixelSamples(x, y, scratch);
  flush(scratch);
  rays_total_ += rays + scratch.batch.raysTraced() - batch_rays_before;
}

void FrameRenderer::traceCentreRays(const tbb::blocked_range2d<int>& tile, TileScratch& scratch, std::uint64_t& rays) {
  std::vector<Eigen::Vector3d>& centre_dirs = scratch.centre_dirs;
  std::vector<RTCRayHit>& centre_rays = scratch.centre_rays;
  centre_dirs.clear(), centre_rays.clear();
  for (int y = tile.rows().begin(); y < tile.rows().end(); ++y)
    for (int x = tile.cols().begin(); x < tile.cols().end(); ++x) {
      centre_dirs.push_back(world_from_cam_rot_ * camera_.rayDirection({x, y}));
      centre_rays.push_back(embreeRay(origin_, centre_dirs.back(), kInfinity, 0.0));
    }
  instant_.intersect(centre_rays.data(), centre_rays.size(), true);
  rays += centre_rays.size();
  size_t k = 0;
  for (int y = tile.rows().begin(); y < tile.rows().end(); ++y)
    for (int x = tile.cols().begin(); x < tile.cols().end(); ++x, ++k) {
      const size_t i = frame_.index(x, y);
      const std::int64_t key = writeAovs(instant_, camera_, origin_, centre_dirs[k], centre_rays[k], cam_from_world_, i, frame_);
      if (filter_) surface_key_[i] = key;
    }
}

void FrameRenderer::queuePixelSamples(int x, int y, TileScratch& scratch) {
  const size_t i = frame_.index(x, y);
  // The fixed grid draws its jitter in sequence (as it always has); an adaptive pixel's samples
  // come in rounds, so each takes its jitter from its own key.
  RandomSequence jitter(options_.seed, RngStream::kRender, i, std::uint64_t{1} << 40);
  for (int s = acc_[i].taken; s < target_; ++s) {
    TileSample& t = scratch.samples.emplace_back(TileSample{i, s, -1, {}});
    if (cache_ && cache_->find(i, s, t.kept)) {
      // The fixed grid's jitter is one sequence through the pixel's samples: drawn as if traced.
      if (grid_) {
        jitter.uniform(), jitter.uniform();
        if (shutter_) jitter.uniform();
      }
      continue;
    }
    PathSampler sampler(options_.sampler, options_.seed, i, static_cast<std::uint64_t>(s));
    double ux, uy, ut = 0.0;
    if (options_.sampler == SamplerKind::kIndependent) {
      if (!grid_) jitter = RandomSequence(options_.seed, RngStream::kRender, i, (std::uint64_t{1} << 40) + static_cast<std::uint64_t>(s));
      // Stratified jitter, warped through the tent filter (exact importance sampling, weight 1).
      ux = ((s % strata_x_) + jitter.uniform()) / strata_x_;
      uy = ((s / strata_x_) + jitter.uniform()) / strata_y_;
      // Shutter times: one stratum per sample, in an order decorrelated from the pixel strata (a
      // fixed odd stride through the strata) so position and time do not alias.
      if (shutter_) ut = ((static_cast<std::uint64_t>(s) * time_stride_ % static_cast<std::uint64_t>(spp_)) + jitter.uniform()) / spp_;
    } else {
      const Eigen::Vector2d u = sampler.get2D();
      ux = u.x(), uy = u.y();
      if (shutter_) ut = sampler.get1D();
    }
    const Eigen::Vector2d px(x + sampleTent(ux), y + sampleTent(std::min(uy, 1.0 - 1e-12)));
    t.slot = static_cast<std::int64_t>(scratch.batch.add(origin_, world_from_cam_rot_ * camera_.rayDirection(px), ut, sampler));
    if (scratch.batch.size() == kBatchPaths) flush(scratch);
  }
}

void FrameRenderer::flush(TileScratch& scratch) {
  scratch.batch.run();
  for (TileSample& t : scratch.samples) {
    if (t.slot >= 0) {
      const PathResult& r = scratch.batch.results()[static_cast<size_t>(t.slot)];
      t.kept = filter_ ? r.parts : PathEstimate{};
      if (!filter_) t.kept.direct = r.radiance;
      if (r.still) cache_->keep(t.pixel, t.sample, t.kept);
    }
    addToFilm(t);
  }
  scratch.samples.clear();
  scratch.batch.clear();
}

void FrameRenderer::addToFilm(const TileSample& t) {
  PixelAccumulator& a = acc_[t.pixel];
  const PathEstimate& e = t.kept;
  // A split sample that landed where the pixel centre did joins the filter; one that landed
  // elsewhere (a pixel on an edge) keeps its own light.
  const bool filtered = e.split && surface_key_[t.pixel] >= 0 && e.first_surface == surface_key_[t.pixel];
  if (filtered) {
    a.sum += e.direct;
    a.incident_sum += e.incident;
    a.throughput_sum += e.throughput;
    a.split += 1.0f;
  } else {
    a.sum += e.total();
  }
  // The filtered share's noise is the filter's to remove: the adaptive stop looks at the rest.
  if (options_.adaptive.enabled) a.moments.add(luminance(filtered ? e.direct : e.total()));
  ++a.taken;
}

void FrameRenderer::resolveFilm() {
  const size_t n = acc_.size();
  std::vector<Rgb> incident;
  if (filter_) {
    std::vector<Rgb> incident_sum(n);
    std::vector<float> split(n);
    for (size_t i = 0; i < n; ++i) incident_sum[i] = acc_[i].incident_sum, split[i] = acc_[i].split;
    incident = filterIncidentRadiance(frame_.width, frame_.height, incident_sum, split, surface_key_, options_.diffuse_filter_radius_px);
  }
  frame_.samples.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Rgb mean =
        (filter_ && acc_[i].split > 0.0f ? Rgb(acc_[i].sum + acc_[i].throughput_sum * incident[i]) : acc_[i].sum) / acc_[i].taken;
    for (int c = 0; c < 3; ++c) frame_.rgb[3 * i + static_cast<size_t>(c)] = static_cast<float>(mean[c]);
    frame_.luminance[i] = static_cast<float>(luminance(mean));
    frame_.samples[i] = static_cast<std::uint32_t>(acc_[i].taken);
  }
}

}  // namespace

Frame renderFrame(const SceneInstant& instant, const CameraModel& camera, const Eigen::Isometry3d& world_from_cam,
                  const RenderOptions& options, StaticSampleCache* cache) {
  options.check();
  if (cache) cache->prepare(instant, static_cast<size_t>(camera.width()) * static_cast<size_t>(camera.height()));
  FrameRenderer renderer(instant, camera, world_from_cam, options, cache);
  return renderer.render();
}

}  // namespace leo::render
