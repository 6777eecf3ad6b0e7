// The sampling strategies in whole frames (the Sobol' sampler, next-event estimation to every light,
// per-pixel adaptive sampling): each unbiased against plain independent samples, adaptive sampling
// spending samples only where the estimate is noisy, and the same bits for any thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "leo/render/path_tracer.h"
#include "leo/core/error.h"
#include "render_scene_helpers.h"

namespace leo::render {
namespace {
using testing::lambert;
using testing::lookingDown;
using testing::poseAt;
using testing::smallBench;
using testing::smallCamera;

double meanLuminance(const Frame& f) {
  return std::accumulate(f.luminance.begin(), f.luminance.end(), 0.0) / static_cast<double>(f.luminance.size());
}

RenderOptions adaptiveOptions() {
  RenderOptions o;
  o.sampler = SamplerKind::kSobol;
  o.adaptive.enabled = true;
  o.adaptive.min_samples_per_pixel = 4;
  o.adaptive.max_samples_per_pixel = 64;
  o.adaptive.target_log_error = 0.05;
  o.adaptive.log_floor_cd_m2 = 1.0;
  return o;
}

TEST(AdaptiveSampling, AnEvenlyLitWallStopsAtTheMinimum) {
  // A panel seen directly fills the view: every sample returns its luminance, the variance is zero.
  SceneDescription d;
  d.materials.push_back(lambert(0.5));
  PanelDesc panel;
  panel.world_from_light = poseAt({0, 0, -1.0});
  panel.width_m = panel.height_m = 20.0;
  panel.emission = PanelEmission::luminance(500.0);
  d.panels.push_back(panel);
  const Scene scene(d);
  const Frame f = renderFrame(*scene.at({}), smallCamera(),
                              poseAt({0, 0, 0}, Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix()), adaptiveOptions());
  ASSERT_EQ(f.samples.size(), f.luminance.size());
  EXPECT_TRUE(std::all_of(f.samples.begin(), f.samples.end(), [](std::uint32_t n) { return n == 4; }));
  for (float l : f.luminance) ASSERT_NEAR(l, 500.0, 1e-3);
}

TEST(AdaptiveSampling, NoisyPixelsGetMoreSamplesAndTheFrameStaysUnbiased) {
  const Scene scene(smallBench());
  const CameraModel cam = smallCamera();
  const auto instant = scene.at({{"mockup", poseAt({0.02, 0, 0}, Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix())}});
  const RenderOptions adaptive = adaptiveOptions();
  const Frame a = renderFrame(*instant, cam, lookingDown(1.2), adaptive);
  const auto [lo, hi] = std::minmax_element(a.samples.begin(), a.samples.end());
  EXPECT_EQ(*lo, 4u);
  EXPECT_EQ(*hi, 64u);
  // Counts are 4 · 2^k, capped.
  for (std::uint32_t n : a.samples) ASSERT_TRUE(n == 4 || n == 8 || n == 16 || n == 32 || n == 64) << n;

  RenderOptions many;
  many.samples_per_pixel = 1024;
  const Frame ref = renderFrame(*instant, cam, lookingDown(1.2), many);
  // The whole frame's mean: the adaptive frame's noise is far below 2 % on 1,700 pixels.
  EXPECT_NEAR(meanLuminance(a) / meanLuminance(ref), 1.0, 0.02);
  // Where the adaptive stop was reached below the cap, the pixel is within a few standard errors
  // of the reference (the reference's own error is 1/4 of the 64-spp cap's at most).
  int reached = 0, within = 0;
  for (size_t i = 0; i < a.luminance.size(); ++i) {
    if (a.samples[i] >= 64 || ref.luminance[i] < 5.0f) continue;
    ++reached;
    const double err =
        std::abs(std::log(static_cast<double>(a.luminance[i]) + 1.0) - std::log(static_cast<double>(ref.luminance[i]) + 1.0));
    within += err < 4.0 * adaptive.adaptive.target_log_error;
  }
  ASSERT_GT(reached, 200);
  EXPECT_GT(static_cast<double>(within) / reached, 0.97);
}

TEST(AdaptiveSampling, SobolFramesMatchIndependentOnesInTheMean) {
  const Scene scene(smallBench());
  const auto instant = scene.at({});
  RenderOptions sobol, independent;
  sobol.sampler = SamplerKind::kSobol;
  sobol.samples_per_pixel = independent.samples_per_pixel = 256;
  const Frame s = renderFrame(*instant, smallCamera(), lookingDown(1.2), sobol);
  const Frame i = renderFrame(*instant, smallCamera(), lookingDown(1.2), independent);
  EXPECT_NEAR(meanLuminance(s) / meanLuminance(i), 1.0, 0.01);
}

TEST(LightSampling, EveryLightAtEveryOrTheFirstVertexOrByEstimateMatchesPowerPicking) {
  // Sun, panel and floor: the frame's mean does not depend on how NEE picks its lights.
  const Scene scene(smallBench());
  const auto instant = scene.at({});
  RenderOptions power;
  power.samples_per_pixel = 256;
  const double reference = meanLuminance(renderFrame(*instant, smallCamera(), lookingDown(1.2), power));
  for (LightSampling mode : {LightSampling::kAll, LightSampling::kAllAtFirstVertex, LightSampling::kEstimated}) {
    RenderOptions o = power;
    o.light_sampling = mode;
    EXPECT_NEAR(meanLuminance(renderFrame(*instant, smallCamera(), lookingDown(1.2), o)) / reference, 1.0, 0.01) << static_cast<int>(mode);
  }
}

// A 20 m Lambertian plane (albedo 0.5) under `sun` and a 2 m panel 3 m above it.
SceneDescription planeUnderPanel(const SunDesc& sun) {
  SceneDescription d;
  d.materials.push_back(lambert(0.5));
  d.shapes.push_back({"plane", makeRectangle(20.0, 20.0), 0, 1, ""});
  d.suns.push_back(sun);
  PanelDesc panel;
  panel.world_from_light = poseAt({0.0, 0.0, 3.0}, Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix());
  panel.width_m = panel.height_m = 2.0;
  panel.emission = PanelEmission::luminance(300.0);
  d.panels.push_back(panel);
  return d;
}

TEST(LightSampling, EveryLightRemovesThePickFromAnEvenlyLitPlane) {
  // A Lambertian plane under the sun and a panel: with a shadow ray to each light, every sample
  // of a pixel sees both, so pixels differ only by the panel's own area sampling; picking one
  // light by power leaves most samples with the sun alone.
  SunDesc sun;
  sun.direction_to_sun_world = Eigen::Vector3d::UnitZ();
  sun.illuminance_lux = 1000.0;
  const Scene scene(planeUnderPanel(sun));
  auto spread = [&](LightSampling mode) {
    RenderOptions o;
    o.samples_per_pixel = 4;
    o.max_depth = 1;
    o.light_sampling = mode;
    const Frame f = renderFrame(*scene.at({}), smallCamera(), lookingDown(1.0), o);
    const double m = meanLuminance(f);
    double v = 0.0;
    for (const double l : f.luminance) v += (l - m) * (l - m);
    return std::sqrt(v / static_cast<double>(f.luminance.size())) / m;
  };
  EXPECT_LT(spread(LightSampling::kAll), 0.5 * spread(LightSampling::kPower));
}

TEST(LightSampling, ByEstimateSpendsADiffuseVertexsShadowRayOnTheLightThatLightsIt) {
  // A Lambertian floor lit by two dim panels, and a sun lamp whose beam misses what the camera
  // sees: picked by power the sun takes almost every shadow ray and finds nothing; by estimate the
  // panels do, and the floor's error comes within √2 of a ray to every light's (the two panels
  // share the samples) at one shadow ray a vertex.
  SunDesc sun;
  sun.direction_to_sun_world = Eigen::Vector3d(1.0, 0.0, 0.2);
  sun.illuminance_lux = 500000.0;
  sun.aperture_radius_m = 0.2, sun.aperture_distance_m = 2.0, sun.aperture_target = Eigen::Vector3d(0.0, 0.0, 1.5);
  SceneDescription d = planeUnderPanel(sun);
  PanelDesc panel = d.panels[0];
  panel.world_from_light = poseAt({1.0, 0.5, 2.0}, Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix());
  d.panels.push_back(panel);
  const Scene scene(d);
  ASSERT_GT(scene.lightSelectionPmf()[0], 0.85);  // the sun's share by power
  struct Result {
    Frame frame;
    double mean;
  };
  auto render = [&](LightSampling mode, int spp) {
    RenderOptions o;
    o.samples_per_pixel = spp;
    o.max_depth = 1;
    o.light_sampling = mode;
    Frame f = renderFrame(*scene.at({}), smallCamera(), lookingDown(1.0), o);
    const double m = meanLuminance(f);
    return Result{std::move(f), m};
  };
  const Result reference = render(LightSampling::kAll, 256), power = render(LightSampling::kPower, 4);
  const Result estimated = render(LightSampling::kEstimated, 4), all = render(LightSampling::kAll, 4);
  auto relativeError = [&](const Result& r) {
    double v = 0.0;
    for (size_t i = 0; i < r.frame.luminance.size(); ++i)
      v += std::pow(static_cast<double>(r.frame.luminance[i] / reference.frame.luminance[i]) - 1.0, 2);
    return std::sqrt(v / static_cast<double>(r.frame.luminance.size()));
  };
  EXPECT_NEAR(estimated.mean / reference.mean, 1.0, 0.02);
  EXPECT_LT(relativeError(estimated), 0.5 * relativeError(power)) << relativeError(estimated) << " " << relativeError(power);
  EXPECT_LT(relativeError(estimated), 1.6 * relativeError(all)) << relativeError(estimated) << " " << relativeError(all);
  EXPECT_LT(static_cast<double>(estimated.frame.rays_traced), 0.8 * static_cast<double>(all.frame.rays_traced));
}

TEST(AdaptiveSampling, FramesAreBitIdenticalForOneOrTwoThreads) {
  const Scene scene(smallBench());
  const auto instant = scene.at({{"mockup", poseAt({0.02, 0, 0})}});
  RenderOptions o = adaptiveOptions();
  o.threads = 1;
  const Frame one = renderFrame(*instant, smallCamera(), lookingDown(1.2), o);
  o.threads = 2;
  const Frame two = renderFrame(*instant, smallCamera(), lookingDown(1.2), o);
  EXPECT_EQ(one.rgb, two.rgb);
  EXPECT_EQ(one.samples, two.samples);
}

TEST(AdaptiveSampling, BadOptionsNameTheirField) {
  RenderOptions o = adaptiveOptions();
  o.adaptive.max_samples_per_pixel = 2;
  try {
    o.check();
    FAIL() << "accepted max below min";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "max_samples_per_pixel");
    EXPECT_NE(std::string(e.what()).find("at least min_samples_per_pixel"), std::string::npos) << e.what();
  }
  o = adaptiveOptions();
  o.adaptive.target_log_error = 0.0;
  EXPECT_THROW(o.check(), OptionError);
  o = adaptiveOptions();
  o.adaptive.log_floor_cd_m2 = -1.0;
  EXPECT_THROW(o.check(), OptionError);
}

}  // namespace
}  // namespace leo::render
