#include "leo/render/path_tracer.h"

#include <fmt/format.h>
#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <numeric>

#include "leo/core/error.h"
#include "leo/core/rng.h"
#include "leo/render/diffuse_filter.h"
#include "leo/render/sampling.h"

namespace leo::render {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Offsets a new ray's origin off the surface: Embree hits are float, ~1e-7 relative.
Eigen::Vector3d offsetOrigin(const SurfaceHit& hit) {
  return hit.p + hit.ng * (1e-5 * std::max(1.0, hit.p.cwiseAbs().maxCoeff()));
}

int pickLight(const double* pmf, size_t n, double u) {
  double acc = 0.0;
  for (size_t i = 0; i < n; ++i) {
    acc += pmf[i];
    if (u < acc) return static_cast<int>(i);
  }
  for (size_t i = n; i-- > 0;)
    if (pmf[i] > 0.0) return static_cast<int>(i);
  return -1;
}

// LightSampling::kEstimated's pick at a diffuse vertex: by each light's unshadowed illuminance
// there, and a hundredth by power. The estimates are zero only where a light cannot reach the point
// (behind it, outside its beam), so the hundredth is insurance, not a share spent on lights that give nothing.
constexpr size_t kMaxEstimatedLights = 16;
constexpr double kEstimatedShare = 0.99;
// With only_wide, the pick is among the wide lights alone (the others get a shadow ray each).
void estimatedLightPmf(const std::vector<std::unique_ptr<Light>>& lights, const std::vector<double>& power_pmf, const Eigen::Vector3d& p,
                       const Eigen::Vector3d& n, bool only_wide, std::array<double, kMaxEstimatedLights>& out) {
  double total = 0.0, power_total = 0.0;
  for (size_t i = 0; i < lights.size(); ++i) {
    const bool eligible = !only_wide || lights[i]->wide();
    total += out[i] = eligible ? lights[i]->illuminanceEstimateLux(p, n) : 0.0;
    power_total += eligible ? power_pmf[i] : 0.0;
  }
  const double by_estimate = total > 0.0 ? kEstimatedShare : 0.0;
  for (size_t i = 0; i < lights.size(); ++i) {
    const bool eligible = !only_wide || lights[i]->wide();
    const double by_power = eligible && power_total > 0.0 ? power_pmf[i] / power_total : 0.0;
    out[i] = (by_estimate > 0.0 ? by_estimate * out[i] / total : 0.0) + (1.0 - by_estimate) * by_power;
  }
}

}  // namespace

Rgb tracePath(const SceneInstant& instant, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
              const RenderOptions& options, std::uint64_t pixel_index, std::uint64_t sample_index, std::uint64_t* rays_traced, double time) {
  PathSampler sampler(options.sampler, options.seed, pixel_index, sample_index);
  return tracePath(instant, origin, direction, options, sampler, rays_traced, time);
}

Rgb tracePath(const SceneInstant& instant, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
              const RenderOptions& options, PathSampler& sampler, std::uint64_t* rays_traced, double time, const StaticSampleCache* cache,
              bool* still_path, PathEstimate* parts) {
  const Scene& scene = instant.scene();
  const auto& lights = scene.lights();
  const auto& pmf = scene.lightSelectionPmf();

  Rgb radiance = Rgb::Zero(), beta = Rgb::Ones();
  // With `parts` and a diffuse first vertex: what reaches that vertex by way of another surface,
  // and what the wide lights give it directly, apart (path_estimate.h). Light found at vertex
  // `depth` is indirect from depth 1 on for next-event estimates, from depth 2 on for emission;
  // before that it is the first vertex's own light, filtered only if it comes from a wide light.
  Rgb filtered = Rgb::Zero(), first_throughput = Rgb::Zero();
  bool split = false;
  auto lightSink = [&](int depth, bool emission, int light) -> Rgb& {
    if (!split) return radiance;
    const int first_vertex_light = emission ? 1 : 0;
    if (depth > first_vertex_light || (depth == first_vertex_light && lights[static_cast<size_t>(light)]->wide())) return filtered;
    return radiance;
  };
  if (parts) *parts = PathEstimate{};
  Eigen::Vector3d o = origin, d = direction.normalized(), prev_p = origin;
  double prev_pdf = 0.0;
  bool prev_delta = true;  // the camera ray: emission seen directly counts in full

  // Whether the vertex a BSDF-sampled ray left from sampled every light (its MIS weights need it),
  // and else the probabilities it picked lights with.
  bool prev_all_lights = false;
  std::array<double, kMaxEstimatedLights> estimated_pmf{};
  const bool can_estimate = options.light_sampling == LightSampling::kEstimated && lights.size() <= kMaxEstimatedLights;
  const double* prev_pmf = pmf.data();
  // MIS weight of emission found by a BSDF-sampled ray.
  auto emissionWeight = [&](int light, const Eigen::Vector3d& hit_on_light) {
    if (prev_delta) return 1.0;
    const double pick = prev_all_lights ? 1.0 : prev_pmf[static_cast<size_t>(light)];
    return powerHeuristic(prev_pdf, pick * lights[static_cast<size_t>(light)]->pdf(prev_p, d, hit_on_light));
  };

  // Whether every ray so far kept clear of the moving groups (StaticSampleCache).
  bool still = cache != nullptr;
  auto noteRay = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& along, double t_max) {
    still = still && cache->rayAvoidsMovingGroups(from, along, t_max);
  };

  std::uint64_t rays = 0;
  for (int depth = 0;; ++depth) {
    ++rays;
    const auto hit = instant.intersect(o, d, kInfinity, time);
    if (still) {
      if (hit) still = cache->groupIsStill(hit->instance);
      noteRay(o, d, hit ? hit->t : kInfinity);
    }
    if (!hit) {
      for (size_t li = 0; li < lights.size(); ++li)
        if (lights[li]->atInfinity()) {
          const Rgb le = lights[li]->radiance(d, Eigen::Vector3d::Zero());
          if ((le > 0.0).any()) lightSink(depth, true, static_cast<int>(li)) += beta * le * emissionWeight(static_cast<int>(li), Eigen::Vector3d::Zero());
        }
      break;
    }
    if (hit->light >= 0) {  // lights are black apart from what they emit
      lightSink(depth, true, hit->light) += beta * lights[static_cast<size_t>(hit->light)]->radiance(d, hit->p) * emissionWeight(hit->light, hit->p);
      break;
    }
    if (depth >= options.max_depth) break;

    const Material& material = scene.material(hit->shape);
    // Keep the shading frame consistent with what the viewer sees: an interpolated normal that
    // faces away from the viewer falls back to the geometric one.
    // The mesh's tangent orients anisotropic roughness; without one any frame around the normal does.
    const bool has_tangent = hit->tangent.squaredNorm() > 0.0;
    auto frameAround = [&](const Eigen::Vector3d& n) { return has_tangent ? Frame3::fromNormalTangent(n, hit->tangent) : Frame3::fromNormal(n); };
    Frame3 frame = frameAround(hit->ns);
    Eigen::Vector3d wo = frame.toLocal(-d);
    if (wo.z() <= 0.0) {
      frame = frameAround(hit->ng);
      wo = frame.toLocal(-d);
    }
    const Eigen::Vector3d p_out = offsetOrigin(*hit);
    if (depth == 0 && parts && material.isDiffuse()) {
      split = true;
      parts->first_surface = diffuseSurfaceKey(hit->shape, hit->ng);
    }

    // Next-event estimation: one light picked by power, or every light (LightSampling).
    // The independent sampler draws these in the order they are asked for, as before there was a
    // choice of samplers, so its frames are unchanged.
    auto sampleLight = [&](int li, const Eigen::Vector2d& u_on_light, double pick_probability) {
      const Light& light = *lights[static_cast<size_t>(li)];
      const auto ls = light.sample(hit->p, u_on_light.x(), u_on_light.y());
      if (!ls || ls->wi.dot(hit->ng) <= 0.0) return;
      const Eigen::Vector3d wi = frame.toLocal(ls->wi);
      const Rgb f = hit->tint * material.eval(wo, wi) * std::abs(wi.z());
      if (!(f > 0.0).any()) return;
      // The shadow ray starts at the offset origin and stops just short of the light's own
      // rectangle, which is in the scene.
      bool visible;
      ++rays;
      if (std::isfinite(ls->distance)) {
        const Eigen::Vector3d to_light = hit->p + ls->wi * ls->distance - p_out;
        const double dist = to_light.norm();
        visible = !instant.occluded(p_out, to_light / dist, dist * (1.0 - 1e-4), time);
        noteRay(p_out, to_light / dist, dist * (1.0 - 1e-4));
      } else {
        visible = !instant.occluded(p_out, ls->wi, kInfinity, time);
        noteRay(p_out, ls->wi, kInfinity);
      }
      if (!visible) return;
      const double light_pdf = pick_probability * ls->pdf;
      const double w = ls->delta ? 1.0 : powerHeuristic(light_pdf, material.pdf(wo, wi));
      lightSink(depth, false, li) += beta * f * ls->radiance * (w / light_pdf);
    };
    const bool all_lights = options.light_sampling == LightSampling::kAll ||
                            (options.light_sampling == LightSampling::kAllAtFirstVertex && depth == 0) ||
                            (can_estimate && depth == 0 && !material.isDiffuse());
    const double* vertex_pmf = pmf.data();
    // Where the diffuse filter averages the wide lights' light, the sharp ones get a shadow ray
    // each: a pick between the two kinds would leave the unfiltered share a coin toss.
    const bool sharp_apart = can_estimate && split && depth == 0;
    if (can_estimate && material.isDiffuse()) {
      estimatedLightPmf(lights, pmf, hit->p, frame.n, sharp_apart, estimated_pmf);
      vertex_pmf = estimated_pmf.data();
    }
    if (all_lights) {
      if (!material.isDelta())
        for (size_t li = 0; li < lights.size(); ++li) sampleLight(static_cast<int>(li), sampler.get2D(), 1.0);
    } else if (sharp_apart) {
      for (size_t li = 0; li < lights.size(); ++li)
        if (!lights[li]->wide()) sampleLight(static_cast<int>(li), sampler.get2D(), 1.0);
      const double u_light = sampler.get1D();
      const Eigen::Vector2d u_on_light = sampler.get2D();
      const int li = pickLight(vertex_pmf, lights.size(), u_light);
      if (li >= 0) sampleLight(li, u_on_light, vertex_pmf[static_cast<size_t>(li)]);  // -1: no wide light
      // For the MIS weight of a light the next ray finds: the sharp ones were each sampled for sure.
      for (size_t i = 0; i < lights.size(); ++i)
        if (!lights[i]->wide()) estimated_pmf[i] = 1.0;
    } else {
      const double u_light = sampler.get1D();
      const Eigen::Vector2d u_on_light = sampler.get2D();
      if (!material.isDelta() && !lights.empty()) {
        const int li = pickLight(vertex_pmf, lights.size(), u_light);
        if (li >= 0) sampleLight(li, u_on_light, vertex_pmf[static_cast<size_t>(li)]);
      }
    }

    // BSDF sampling continues the path.
    double u_lobe;
    Eigen::Vector2d u_dir;
    if (sampler.kind() == SamplerKind::kIndependent) {
      // The order GCC drew these in before the samplers were split out (function arguments right
      // to left), kept so that independent-sampler frames stay bit-identical to earlier builds'.
      const double u2 = sampler.get1D(), u1 = sampler.get1D();
      u_lobe = sampler.get1D();
      u_dir = {u1, u2};
    } else {
      u_lobe = sampler.get1D();
      u_dir = sampler.get2D();
    }
    const auto bs = material.sample(wo, Eigen::Vector3d(u_lobe, u_dir.x(), u_dir.y()));
    if (!bs) break;
    const Eigen::Vector3d wi_world = frame.toWorld(bs->wi);
    if (wi_world.dot(hit->ng) <= 0.0) break;  // reflection only: no light passes through surfaces
    beta *= hit->tint * bs->f * (std::abs(bs->wi.z()) / bs->pdf);
    if (split && depth == 0) {
      first_throughput = beta;
      if (options.diffuse_filter_path_share < 1.0) {
        if (!(sampler.get1D() < options.diffuse_filter_path_share)) break;
        beta /= options.diffuse_filter_path_share;
      }
    }
    prev_pdf = bs->pdf;
    prev_delta = bs->delta;
    prev_all_lights = all_lights;
    prev_pmf = vertex_pmf;
    prev_p = hit->p;
    o = p_out;
    d = wi_world.normalized();

    if (depth + 1 >= options.roulette_start_depth) {
      const double survive = std::min(1.0, beta.maxCoeff());
      if (!(sampler.get1D() < survive)) break;
      beta /= survive;
    }
  }
  if (rays_traced) *rays_traced += rays;
  if (still_path) *still_path = still;
  if (parts) {
    if (split && (first_throughput > 0.0).all()) {
      // The first vertex's weight is the albedo, on its own light as on the light it passes on
      // (roulette's factors stay in): dividing by it leaves the radiance that arrived there.
      parts->direct = radiance;
      parts->split = true;
      parts->throughput = first_throughput;
      parts->incident = filtered / first_throughput;
    } else {
      // No bounce left the first vertex (or a colour channel of it is black): nothing to filter.
      parts->direct = radiance + filtered;
      parts->split = false;
    }
    return parts->total();
  }
  return radiance;
}

namespace {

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

// The AOVs from the ray through the pixel centre (one ray); returns the diffuse filter's key of the
// surface it lands on (-1: not a diffuse one).
std::int64_t writeAovs(const SceneInstant& instant, const CameraModel& camera, const Eigen::Vector3d& origin, const Eigen::Matrix3d& world_from_cam_rot,
                       const Eigen::Isometry3d& cam_from_world, int x, int y, Frame& frame) {
  const size_t i = frame.index(x, y);
  const Eigen::Vector3d d = world_from_cam_rot * camera.rayDirection({x, y});
  const auto hit = instant.intersect(origin, d, kInfinity);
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
  for (bool first_round = true;; first_round = false) {
    auto renderTile = [&](const tbb::blocked_range2d<int>& tile) {
      std::uint64_t rays = 0;
      for (int y = tile.rows().begin(); y < tile.rows().end(); ++y)
        for (int x = tile.cols().begin(); x < tile.cols().end(); ++x) {
          const size_t i = frame.index(x, y);
          if (!active[i]) continue;
          // The fixed grid draws its jitter in sequence (as it always has); an adaptive pixel's
          // samples come in rounds, so each takes its jitter from its own key.
          RandomSequence jitter(options.seed, RngStream::kRender, i, std::uint64_t{1} << 40);
          auto samplePath = [&](int s) -> PathEstimate {
            PathEstimate kept;
            if (cache && cache->find(i, s, kept)) {
              // The fixed grid's jitter is one sequence through the pixel's samples: drawn as if traced.
              if (grid) {
                jitter.uniform(), jitter.uniform();
                if (shutter) jitter.uniform();
              }
              return kept;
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
            bool still = false;
            PathEstimate e;
            const Rgb l = tracePath(instant, origin, world_from_cam_rot * camera.rayDirection(px), options, sampler, &rays, ut, cache, &still,
                                    filter ? &e : nullptr);
            if (!filter) e.direct = l;
            if (still) cache->keep(i, s, e);
            return e;
          };
          if (first_round) {
            const std::int64_t key = writeAovs(instant, camera, origin, world_from_cam_rot, cam_from_world, x, y, frame);
            if (filter) surface_key[i] = key;
            ++rays;
          }
          PixelAccumulator& a = acc[i];
          for (; a.taken < target; ++a.taken) {
            const PathEstimate e = samplePath(a.taken);
            // A split sample that landed where the pixel centre did joins the filter; one that
            // landed elsewhere (a pixel on an edge) keeps its own light.
            const bool filtered = e.split && surface_key[i] >= 0 && e.first_surface == surface_key[i];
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
          }
        }
      rays_total += rays;
    };
    const tbb::blocked_range2d<int> all(0, camera.height(), 16, 0, camera.width(), 16);
    if (options.threads > 0) {
      tbb::task_arena arena(options.threads);
      arena.execute([&] { tbb::parallel_for(all, renderTile); });
    } else {
      tbb::parallel_for(all, renderTile);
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
