#pragma once
// Unidirectional path tracing with next-event estimation and BSDF sampling of every light, combined by
// multiple importance sampling (power heuristic); one light picked in proportion to its power, or
// every light (LightSampling); unbiased Russian roulette. Each pixel's samples are keyed by (seed,
// pixel, sample), from independent draws or Owen-scrambled Sobol' points (path_sampler.h): the same
// pixel gets the same sequence in every frame and the output is bit-identical for any number of
// threads, with or without per-pixel adaptive sampling.
#include <Eigen/Geometry>
#include <cstdint>

#include "leo/render/camera_model.h"
#include "leo/render/frame.h"
#include "leo/render/path_estimate.h"
#include "leo/render/path_sampler.h"
#include "leo/render/scene.h"
#include "leo/render/static_sample_cache.h"

namespace leo::render {

// Per-pixel adaptive sampling: a pixel takes min_samples_per_pixel samples, then doubles its count
// while the largest standard error of ln(Y + log_floor_cd_m2) in its 3 × 3 neighbourhood is above
// target_log_error, up to max_samples_per_pixel. A log-intensity sensor sees relative noise, so a black wall
// stops early only where its absolute noise is small too; the floor keeps pixels far below what the
// sensor resolves from asking for samples nobody sees.
struct AdaptiveSamplingOptions {
  bool enabled = false;
  int min_samples_per_pixel = 4;
  int max_samples_per_pixel = 256;
  double target_log_error = 0.02;  // natural-log units, as the DVS thresholds
  double log_floor_cd_m2 = 0.1;
  void check() const;

  template <class Archive>
  void visit(Archive& a) {
    a("enabled", enabled,
      "a pixel doubles its samples while the largest standard error of ln(Y + floor) in its 3 × 3 neighbourhood is above the target");
    a("min_samples_per_pixel", min_samples_per_pixel, "every pixel's first pass");
    a("max_samples_per_pixel", max_samples_per_pixel, "no pixel takes more");
    a("target_log_error", target_log_error, "standard error of ln(Y + floor) to reach, natural-log units like the DVS thresholds");
    a("log_floor_cd_m2", log_floor_cd_m2, "added to the luminance before the log");
  }
};

// Next-event estimation at each path vertex: one light picked in proportion to its power, or a
// shadow ray to every light, at every vertex or only where the camera ray lands (deeper vertices
// pick by power). With a 130 klx sun beside dim panels and a small light by the camera, power picks
// the sun nine times in ten, and the panels' and the co-located light's reflections in the foil and
// the ring (what the detector looks at) are left to a few rare samples. kEstimated: every light
// where the camera ray lands on a glossy surface (whose reflections of each lamp matter); at a
// diffuse vertex one light, picked in proportion to the illuminance it would give there unshadowed
// (a hundredth by power, so that no light is ever left out); elsewhere by power. A black
// wall then spends its one shadow ray on the lamp that lights it, not on the sun whose beam it is
// outside. Where the diffuse filter takes the wide lights' light (diffuse_filter.h), the sharp
// lights get a shadow ray each and the pick is among the wide ones.
enum class LightSampling { kPower, kAll, kAllAtFirstVertex, kEstimated };

struct RenderOptions {
  int samples_per_pixel = 64;  // every pixel's count, unless adaptive sampling is enabled
  AdaptiveSamplingOptions adaptive;
  SamplerKind sampler = SamplerKind::kIndependent;
  LightSampling light_sampling = LightSampling::kPower;
  int max_depth = 6;  // path vertices after the camera
  int roulette_start_depth = 3;
  // Where the camera ray lands on a diffuse surface, the light it receives from other surfaces and
  // from the wide lamps is averaged over the pixels within this radius on the same flat piece of
  // surface (diffuse_filter.h); 0: every pixel keeps its own.
  int diffuse_filter_radius_px = 0;
  // The share of those samples that go on past the diffuse surface, each weighted by its inverse
  // (Russian roulette): the filter averages hundreds of pixels' indirect estimates, which need not
  // all be traced.
  double diffuse_filter_path_share = 1.0;
  std::uint64_t seed = 1;
  int threads = 0;  // 0: all cores
  void check() const;
};

// The diffuse filter's two options' bounds (OptionError names the key), for RenderOptions::check
// and for configs that carry the same keys.
void checkDiffuseFilterOptions(int radius_px, double path_share);

// With a shutter (Scene::during), each sample's path has its own time, stratified over the shutter
// like the pixel position, so the frame is the exposure's average; the AOVs are at the opening.
// With a cache (kept from frame to frame of one camera), samples it holds are taken from it and
// the ones that stay clear of the moving groups are added to it: the frame is the same.
Frame renderFrame(const SceneInstant& scene, const CameraModel& camera, const Eigen::Isometry3d& world_from_cam,
                  const RenderOptions& options, StaticSampleCache* cache = nullptr);

// One path's radiance estimate along a world ray, drawing its numbers from `sampler` (after the
// camera's own dimensions). time: the path's moment in an open shutter, in [0, 1]
// (SceneInstant::hasShutter). With a cache, still_path says whether every ray kept clear of its
// moving groups. With parts, the estimate split for the diffuse filter (path_estimate.h) as well.
Rgb tracePath(const SceneInstant& scene, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const RenderOptions& options,
              PathSampler& sampler, std::uint64_t* rays_traced = nullptr, double time = 0.0, const StaticSampleCache* cache = nullptr,
              bool* still_path = nullptr, PathEstimate* parts = nullptr);
// The same with the options' sampler keyed by (pixel, sample) (exposed for analytic tests).
Rgb tracePath(const SceneInstant& scene, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const RenderOptions& options,
              std::uint64_t pixel_index, std::uint64_t sample_index, std::uint64_t* rays_traced = nullptr, double time = 0.0);

}  // namespace leo::render
