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

Rgb tracePath(const SceneInstant& instant, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
              const RenderOptions& options, std::uint64_t pixel_index, std::uint64_t sample_index, std::uint64_t* rays_traced, double time) {
  PathSampler sampler(options.sampler, options.seed, pixel_index, sample_index);
  return tracePath(instant, origin, direction, options, sampler, rays_traced, time);
}

Rgb tracePath(const SceneInstant& instant, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
              const RenderOptions& options, PathSampler& sampler, std::uint64_t* rays_traced, double time, const StaticSampleCache* cache,
              bool* still_path, PathEstimate* parts) {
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
bool markNoisyPixels(const Accumulators& acc, int width, int height, const AdaptiveSamplingOptions& o, int taken, std::vector<std::uint8_t>& active) {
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
          if (u >= 0 && v >= 0 && u < width && v < height) worst = std::max(worst, error[static_cast<size_t>(v) * static_cast<size_t>(width) + static_cast<size_t>(u)]);
        }
      active[i] = acc[i].taken >= taken && acc[i].taken < o.max_samples_per_pixel && static_cast<double>(worst) > o.target_log_error;
      any = any || active[i];
    }
  return any;
}

}  // namespace

Frame renderFrame(const SceneInstant& instant, const CameraModel& camera, const Eigen::Isometry3d& world_from_cam,
                  const RenderOptions& options, StaticSampleCache* cache) {
  options.check();
  Frame frame(camera.width(), camera.height());
  if (cache) cache->prepare(instant, frame.luminance.size());
  const AdaptiveSamplingOptions& adaptive = options.adaptive;
  const int spp = adaptive.enabled ? adaptive.max_samples_per_pixel : options.samples_per_pixel;
  // Independent samples are stratified over a grid of the fixed count; Sobol' points stratify
  // every power-of-two prefix by themselves, and an adaptive count has no grid to stratify over.
  const bool grid = options.sampler == SamplerKind::kIndependent && !adaptive.enabled;
  const int strata_x = grid ? std::max(1, static_cast<int>(std::sqrt(static_cast<double>(spp)))) : 1;
  const int strata_y = grid ? (spp + strata_x - 1) / strata_x : 1;
  const Eigen::Vector3d origin = world_from_cam.translation();
  const Eigen::Matrix3d world_from_cam_rot = world_from_cam.linear();
  const Eigen::Isometry3d cam_from_world = world_from_cam.inverse();

  const bool shutter = instant.hasShutter();
  // A stride coprime with spp visits every time stratum once.
  std::uint64_t time_stride = static_cast<std::uint64_t>(spp) / 2 + 1;
  while (std::gcd(time_stride, static_cast<std::uint64_t>(spp)) != 1) ++time_stride;

  const size_t n = frame.luminance.size();
  struct PixelAccumulator {
    Rgb sum = Rgb::Zero();
    // The diffuse filter's share: split samples that landed on the surface the pixel centre sees.
    Rgb incident_sum = Rgb::Zero(), throughput_sum = Rgb::Zero();
    float split = 0.0f;
    LuminanceMoments moments;
    int taken = 0;
  };
  std::vector<PixelAccumulator> acc(n);
  const bool filter = options.diffuse_filter_radius_px > 0;
  std::vector<std::int64_t> surface_key(n, -1);
  // Adaptive sampling goes in rounds over the whole frame, so that whether a pixel goes on depends
  // on its neighbours' noise too: a pixel whose few samples all missed a rare bright path (a glint,
  // the sun seen through a crease) has a variance estimate of zero, but its neighbours caught some.
  // Each round's decisions depend only on the last round's complete results: the frame is the
  // same for any thread count.
  std::vector<std::uint8_t> active(n, 1);
  std::atomic<std::uint64_t> rays_total{0};
  int target = adaptive.enabled ? adaptive.min_samples_per_pixel : spp;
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
  tbb::enumerable_thread_specific<TileScratch> scratches(std::cref(instant), std::cref(options), cache, filter);
  for (bool first_round = true;; first_round = false) {
    auto renderTile = [&](const tbb::blocked_range2d<int>& tile) {
      std::uint64_t rays = 0;
      TileScratch& scratch = scratches.local();
      PathBatch& batch = scratch.batch;
      const std::uint64_t batch_rays_before = batch.raysTraced();  // it counts on across tiles
      std::vector<TileSample>& samples = scratch.samples;
      // Traces the batch and adds its samples (and the cached ones queued with them) to their pixels.
      auto flush = [&] {
        batch.run();
        for (TileSample& t : samples) {
          PixelAccumulator& a = acc[t.pixel];
          if (t.slot >= 0) {
            const PathResult& r = batch.results()[static_cast<size_t>(t.slot)];
            t.kept = filter ? r.parts : PathEstimate{};
            if (!filter) t.kept.direct = r.radiance;
            if (r.still) cache->keep(t.pixel, t.sample, t.kept);
          }
          const PathEstimate& e = t.kept;
          // A split sample that landed where the pixel centre did joins the filter; one that
          // landed elsewhere (a pixel on an edge) keeps its own light.
          const bool filtered = e.split && surface_key[t.pixel] >= 0 && e.first_surface == surface_key[t.pixel];
          if (filtered) {
            a.sum += e.direct;
            a.incident_sum += e.incident;
            a.throughput_sum += e.throughput;
            a.split += 1.0f;
          } else {
            a.sum += e.total();
          }
          // The filtered share's noise is the filter's to remove: the adaptive stop looks at the rest.
          if (adaptive.enabled) a.moments.add(luminance(filtered ? e.direct : e.total()));
          ++a.taken;
        }
        samples.clear();
        batch.clear();
      };
      if (first_round) {
        // Every pixel's centre ray, as one stream.
        std::vector<Eigen::Vector3d>& centre_dirs = scratch.centre_dirs;
        std::vector<RTCRayHit>& centre_rays = scratch.centre_rays;
        centre_dirs.clear(), centre_rays.clear();
        for (int y = tile.rows().begin(); y < tile.rows().end(); ++y)
          for (int x = tile.cols().begin(); x < tile.cols().end(); ++x) {
            centre_dirs.push_back(world_from_cam_rot * camera.rayDirection({x, y}));
            centre_rays.push_back(embreeRay(origin, centre_dirs.back(), kInfinity, 0.0));
          }
        instant.intersect(centre_rays.data(), centre_rays.size(), true);
        rays += centre_rays.size();
        size_t k = 0;
        for (int y = tile.rows().begin(); y < tile.rows().end(); ++y)
          for (int x = tile.cols().begin(); x < tile.cols().end(); ++x, ++k) {
            const size_t i = frame.index(x, y);
            const std::int64_t key = writeAovs(instant, camera, origin, centre_dirs[k], centre_rays[k], cam_from_world, i, frame);
            if (filter) surface_key[i] = key;
          }
      }
      for (int y = tile.rows().begin(); y < tile.rows().end(); ++y)
        for (int x = tile.cols().begin(); x < tile.cols().end(); ++x) {
          const size_t i = frame.index(x, y);
          if (!active[i]) continue;
          // The fixed grid draws its jitter in sequence (as it always has); an adaptive pixel's
          // samples come in rounds, so each takes its jitter from its own key.
          RandomSequence jitter(options.seed, RngStream::kRender, i, std::uint64_t{1} << 40);
          for (int s = acc[i].taken; s < target; ++s) {
            TileSample& t = samples.emplace_back(TileSample{i, s, -1, {}});
            if (cache && cache->find(i, s, t.kept)) {
              // The fixed grid's jitter is one sequence through the pixel's samples: drawn as if traced.
              if (grid) {
                jitter.uniform(), jitter.uniform();
                if (shutter) jitter.uniform();
              }
              continue;
            }
            PathSampler sampler(options.sampler, options.seed, i, static_cast<std::uint64_t>(s));
            double ux, uy, ut = 0.0;
            if (options.sampler == SamplerKind::kIndependent) {
              if (!grid) jitter = RandomSequence(options.seed, RngStream::kRender, i, (std::uint64_t{1} << 40) + static_cast<std::uint64_t>(s));
              // Stratified jitter, warped through the tent filter (exact importance sampling, weight 1).
              ux = ((s % strata_x) + jitter.uniform()) / strata_x;
              uy = ((s / strata_x) + jitter.uniform()) / strata_y;
              // Shutter times: one stratum per sample, in an order decorrelated from the pixel strata
              // (a fixed odd stride through the strata) so position and time do not alias.
              if (shutter) ut = ((static_cast<std::uint64_t>(s) * time_stride % static_cast<std::uint64_t>(spp)) + jitter.uniform()) / spp;
            } else {
              const Eigen::Vector2d u = sampler.get2D();
              ux = u.x(), uy = u.y();
              if (shutter) ut = sampler.get1D();
            }
            const Eigen::Vector2d px(x + sampleTent(ux), y + sampleTent(std::min(uy, 1.0 - 1e-12)));
            t.slot = static_cast<std::int64_t>(batch.add(origin, world_from_cam_rot * camera.rayDirection(px), ut, sampler));
            if (batch.size() == kBatchPaths) flush();
          }
        }
      flush();
      rays_total += rays + batch.raysTraced() - batch_rays_before;
    };
    // The simple partitioner always cuts the frame into the same tiles, whatever the thread count,
    // so every batch holds the same paths (path_batch.h); the auto partitioner's cuts depend on stealing.
    const tbb::blocked_range2d<int> all(0, camera.height(), 16, 0, camera.width(), 16);
    if (options.threads > 0) {
      tbb::task_arena arena(options.threads);
      arena.execute([&] { tbb::parallel_for(all, renderTile, tbb::simple_partitioner()); });
    } else {
      tbb::parallel_for(all, renderTile, tbb::simple_partitioner());
    }
    if (!adaptive.enabled || target >= adaptive.max_samples_per_pixel) break;
    if (!markNoisyPixels(acc, frame.width, frame.height, adaptive, target, active)) break;
    target = std::min(2 * target, adaptive.max_samples_per_pixel);
  }
  std::vector<Rgb> incident;
  if (filter) {
    std::vector<Rgb> incident_sum(n);
    std::vector<float> split(n);
    for (size_t i = 0; i < n; ++i) incident_sum[i] = acc[i].incident_sum, split[i] = acc[i].split;
    incident = filterIncidentRadiance(frame.width, frame.height, incident_sum, split, surface_key, options.diffuse_filter_radius_px);
  }
  frame.samples.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Rgb mean = (filter && acc[i].split > 0.0f ? Rgb(acc[i].sum + acc[i].throughput_sum * incident[i]) : acc[i].sum) / acc[i].taken;
    for (int c = 0; c < 3; ++c) frame.rgb[3 * i + static_cast<size_t>(c)] = static_cast<float>(mean[c]);
    frame.luminance[i] = static_cast<float>(luminance(mean));
    frame.samples[i] = static_cast<std::uint32_t>(acc[i].taken);
  }
  frame.rays_traced = rays_total.load();
  return frame;
}

}  // namespace leo::render
