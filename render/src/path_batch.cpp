#include "leo/render/path_batch.h"

#include <array>
#include <cmath>
#include <limits>

#include "leo/render/diffuse_filter.h"
#include "leo/render/sampling.h"

namespace leo::render {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Offsets a new ray's origin off the surface: Embree hits are float, ~1e-7 relative.
Eigen::Vector3d offsetOrigin(const SurfaceHit& hit) { return hit.p + hit.ng * (1e-5 * std::max(1.0, hit.p.cwiseAbs().maxCoeff())); }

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
constexpr size_t kMaxEstimatedLights = PathBatch::kMaxEstimatedLights;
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

struct PathBatch::State {
  State(const PathSampler& s, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t, bool cached)
      : sampler(s), o(origin), d(unit(direction)), prev_p(origin), time(t), still(cached) {}
  PathSampler sampler;
  Eigen::Vector3d o, d, prev_p;
  double time = 0.0;
  Rgb radiance = Rgb::Zero(), beta = Rgb::Ones();
  // With the filter's split and a diffuse first vertex: what reaches that vertex by way of another
  // surface, and what the wide lights give it directly, apart (path_estimate.h). Light found at
  // vertex `depth` is indirect from depth 1 on for next-event estimates, from depth 2 on for
  // emission; before that it is the first vertex's own light, filtered only if it comes from a wide light.
  Rgb filtered = Rgb::Zero(), first_throughput = Rgb::Zero();
  bool split = false;
  std::int64_t first_surface = -1;
  int depth = 0;
  double prev_pdf = 0.0;
  bool prev_delta = true;  // the camera ray: emission seen directly counts in full
  // Whether the vertex a BSDF-sampled ray left from sampled every light (its MIS weights need it),
  // and else whether it picked lights by estimated_pmf (or else by power).
  bool prev_all_lights = false, prev_pmf_estimated = false;
  // Whether every ray so far kept clear of the moving groups (StaticSampleCache).
  bool still = false;
};

// A next-event estimate waiting for its shadow ray: what it adds where, if the light is visible.
struct PathBatch::Shadow {
  std::uint32_t path;
  std::uint32_t light;
  bool to_filtered;
  Rgb contribution;
};

PathBatch::PathBatch(const SceneInstant& instant, const RenderOptions& options, const StaticSampleCache* cache, bool split_for_filter)
    : instant_(instant),
      options_(options),
      cache_(cache),
      split_for_filter_(split_for_filter),
      can_estimate_(options.light_sampling == LightSampling::kEstimated && instant.scene().lights().size() <= kMaxEstimatedLights) {}

PathBatch::~PathBatch() = default;

std::size_t PathBatch::size() const { return paths_.size(); }

std::size_t PathBatch::add(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double time, const PathSampler& sampler) {
  paths_.emplace_back(sampler, origin, direction, time, cache_ != nullptr);
  results_.emplace_back();
  if (can_estimate_) estimated_pmfs_.emplace_back();
  return paths_.size() - 1;
}

const PathSampler& PathBatch::sampler(std::size_t slot) const { return paths_[slot].sampler; }

void PathBatch::clear() {
  paths_.clear();
  results_.clear();
  estimated_pmfs_.clear();
}

bool PathBatch::shade(State& path, const RTCRayHit& traced) {
  const Scene& scene = instant_.scene();
  const auto& lights = scene.lights();
  const auto& pmf = scene.lightSelectionPmf();
  const int depth = path.depth;
  const Eigen::Vector3d& d = path.d;
  const std::uint32_t path_index = static_cast<std::uint32_t>(&path - paths_.data());
  // Only LightSampling::kEstimated keeps a pick per path (beside the paths: most renders have none).
  std::array<double, kMaxEstimatedLights>* estimated_pmf = can_estimate_ ? &estimated_pmfs_[path_index] : nullptr;
  auto sinkIsFiltered = [&](bool emission, int light) {
    if (!path.split) return false;
    const int first_vertex_light = emission ? 1 : 0;
    return depth > first_vertex_light || (depth == first_vertex_light && lights[static_cast<size_t>(light)]->wide());
  };
  auto sink = [&](bool emission, int light) -> Rgb& { return sinkIsFiltered(emission, light) ? path.filtered : path.radiance; };
  const double* prev_pmf = path.prev_pmf_estimated ? estimated_pmf->data() : pmf.data();
  // MIS weight of emission found by a BSDF-sampled ray.
  auto emissionWeight = [&](int light, const Eigen::Vector3d& hit_on_light) {
    if (path.prev_delta) return 1.0;
    const double pick = path.prev_all_lights ? 1.0 : prev_pmf[static_cast<size_t>(light)];
    return powerHeuristic(path.prev_pdf, pick * lights[static_cast<size_t>(light)]->pdf(path.prev_p, d, hit_on_light));
  };
  auto noteRay = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& along, double t_max) {
    path.still = path.still && cache_->rayAvoidsMovingGroups(from, along, t_max);
  };

  ++rays_;
  const auto hit = instant_.surfaceHit(traced, path.o, d, path.time);
  if (path.still) {
    if (hit) path.still = cache_->groupIsStill(hit->instance);
    noteRay(path.o, d, hit ? hit->t : kInfinity);
  }
  if (!hit) {
    for (size_t li = 0; li < lights.size(); ++li)
      if (lights[li]->atInfinity()) {
        const Rgb le = lights[li]->radiance(d, Eigen::Vector3d::Zero());
        if ((le > 0.0).any())
          sink(true, static_cast<int>(li)) += path.beta * le * emissionWeight(static_cast<int>(li), Eigen::Vector3d::Zero());
      }
    return false;
  }
  if (hit->light >= 0) {  // lights are black apart from what they emit
    sink(true, hit->light) += path.beta * lights[static_cast<size_t>(hit->light)]->radiance(d, hit->p) * emissionWeight(hit->light, hit->p);
    return false;
  }
  if (depth >= options_.max_depth) return false;

  const Material& material = scene.material(hit->shape);
  // Keep the shading frame consistent with what the viewer sees: an interpolated normal that
  // faces away from the viewer falls back to the geometric one.
  // The mesh's tangent orients anisotropic roughness; without one any frame around the normal does.
  const bool has_tangent = hit->tangent.squaredNorm() > 0.0;
  auto frameAround = [&](const Eigen::Vector3d& n) {
    return has_tangent ? Frame3::fromNormalTangent(n, hit->tangent) : Frame3::fromNormal(n);
  };
  Frame3 frame = frameAround(hit->ns);
  Eigen::Vector3d wo = frame.toLocal(-d);
  if (wo.z() <= 0.0) {
    frame = frameAround(hit->ng);
    wo = frame.toLocal(-d);
  }
  const Eigen::Vector3d p_out = offsetOrigin(*hit);
  if (depth == 0 && split_for_filter_ && material.isDiffuse()) {
    path.split = true;
    path.first_surface = diffuseSurfaceKey(hit->shape, hit->ng);
  }

  // Next-event estimation: one light picked by power, or every light (LightSampling). The shadow
  // ray is queued with what it would add; run() traces the queue and adds what is visible.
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
    ++rays_;
    RTCRay ray;
    if (std::isfinite(ls->distance)) {
      const Eigen::Vector3d to_light = hit->p + ls->wi * ls->distance - p_out;
      const double dist = to_light.norm();
      ray = embreeRay(p_out, to_light / dist, dist * (1.0 - 1e-4), path.time).ray;
      if (path.still) noteRay(p_out, to_light / dist, dist * (1.0 - 1e-4));
    } else {
      ray = embreeRay(p_out, ls->wi, kInfinity, path.time).ray;
      if (path.still) noteRay(p_out, ls->wi, kInfinity);
    }
    const double light_pdf = pick_probability * ls->pdf;
    const double w = ls->delta ? 1.0 : powerHeuristic(light_pdf, material.pdf(wo, wi));
    shadow_rays_.push_back(ray);
    shadows_.push_back(
        {path_index, static_cast<std::uint32_t>(li), sinkIsFiltered(false, li), Rgb(path.beta * f * ls->radiance * (w / light_pdf))});
  };
  const bool all_lights = options_.light_sampling == LightSampling::kAll ||
                          (options_.light_sampling == LightSampling::kAllAtFirstVertex && depth == 0) ||
                          (can_estimate_ && depth == 0 && !material.isDiffuse());
  bool vertex_pmf_estimated = false;
  // Where the diffuse filter averages the wide lights' light, the sharp ones get a shadow ray
  // each: a pick between the two kinds would leave the unfiltered share a coin toss.
  const bool sharp_apart = can_estimate_ && path.split && depth == 0;
  if (can_estimate_ && material.isDiffuse()) {
    estimatedLightPmf(lights, pmf, hit->p, frame.n, sharp_apart, *estimated_pmf);
    vertex_pmf_estimated = true;
  }
  const double* vertex_pmf = vertex_pmf_estimated ? estimated_pmf->data() : pmf.data();
  PathSampler& sampler = path.sampler;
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
      if (!lights[i]->wide()) (*estimated_pmf)[i] = 1.0;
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
  if (!bs) return false;
  const Eigen::Vector3d wi_world = frame.toWorld(bs->wi);
  if (wi_world.dot(hit->ng) <= 0.0) return false;  // reflection only: no light passes through surfaces
  path.beta *= hit->tint * bs->f * (std::abs(bs->wi.z()) / bs->pdf);
  if (path.split && depth == 0) {
    path.first_throughput = path.beta;
    if (options_.diffuse_filter_path_share < 1.0) {
      if (!(sampler.get1D() < options_.diffuse_filter_path_share)) return false;
      path.beta /= options_.diffuse_filter_path_share;
    }
  }
  path.prev_pdf = bs->pdf;
  path.prev_delta = bs->delta;
  path.prev_all_lights = all_lights;
  path.prev_pmf_estimated = vertex_pmf_estimated;
  path.prev_p = hit->p;
  path.o = p_out;
  path.d = wi_world;  // a unit vector in an orthonormal frame: unit to 2e-15 (measured), no need to divide

  if (depth + 1 >= options_.roulette_start_depth) {
    const double survive = std::min(1.0, path.beta.maxCoeff());
    if (!(sampler.get1D() < survive)) return false;
    path.beta /= survive;
  }
  ++path.depth;
  return true;
}

void PathBatch::traceShadowRaysByLight() {
  // Counting sort by light, keeping path order within each: the packets then hold rays from
  // neighbouring points to one light (parallel ones to the sun): the bench frame in 286 ms against
  // 292 in path order.
  const size_t n_lights = instant_.scene().lights().size();
  light_starts_.assign(n_lights + 1, 0);
  for (const Shadow& s : shadows_) ++light_starts_[s.light + 1];
  for (size_t i = 1; i <= n_lights; ++i) light_starts_[i] += light_starts_[i - 1];
  sorted_shadow_rays_.resize(shadow_rays_.size());
  sorted_at_.resize(shadow_rays_.size());
  for (size_t k = 0; k < shadows_.size(); ++k) {
    const std::uint32_t at = light_starts_[shadows_[k].light]++;
    sorted_at_[k] = at;
    sorted_shadow_rays_[at] = shadow_rays_[k];
  }
  instant_.occluded(sorted_shadow_rays_.data(), sorted_shadow_rays_.size(), false);
  for (size_t k = 0; k < shadows_.size(); ++k) shadow_rays_[k].tfar = sorted_shadow_rays_[sorted_at_[k]].tfar;
}

void PathBatch::run() {
  live_.clear();
  for (std::uint32_t i = 0; i < paths_.size(); ++i) live_.push_back(i);
  for (bool camera_rays = true; !live_.empty(); camera_rays = false) {
    rays_out_.resize(live_.size());
    for (size_t k = 0; k < live_.size(); ++k) {
      const State& p = paths_[live_[k]];
      rays_out_[k] = embreeRay(p.o, p.d, kInfinity, p.time);
    }
    instant_.intersect(rays_out_.data(), rays_out_.size(), camera_rays);
    shadow_rays_.clear();
    shadows_.clear();
    next_live_.clear();
    ended_.clear();
    for (size_t k = 0; k < live_.size(); ++k) (shade(paths_[live_[k]], rays_out_[k]) ? next_live_ : ended_).push_back(live_[k]);
    traceShadowRaysByLight();
    for (size_t k = 0; k < shadows_.size(); ++k) {
      if (shadow_rays_[k].tfar < 0.0f) continue;
      State& p = paths_[shadows_[k].path];
      (shadows_[k].to_filtered ? p.filtered : p.radiance) += shadows_[k].contribution;
    }
    for (const std::uint32_t i : ended_) {
      const State& p = paths_[i];
      PathResult& r = results_[i];
      r.still = p.still;
      if (!split_for_filter_) {
        r.radiance = p.radiance;
        continue;
      }
      if (p.split && (p.first_throughput > 0.0).all()) {
        // The first vertex's weight is the albedo, on its own light as on the light it passes on
        // (roulette's factors stay in): dividing by it leaves the radiance that arrived there.
        r.parts.direct = p.radiance;
        r.parts.split = true;
        r.parts.first_surface = p.first_surface;
        r.parts.throughput = p.first_throughput;
        r.parts.incident = p.filtered / p.first_throughput;
      } else {
        // No bounce left the first vertex (or a colour channel of it is black): nothing to filter.
        r.parts.direct = p.radiance + p.filtered;
        r.parts.split = false;
        r.parts.first_surface = p.first_surface;
      }
      r.radiance = r.parts.total();
    }
    live_.swap(next_live_);
  }
}

}  // namespace leo::render
