// The shadow-free estimate of the lamps' light at glossy vertices (shadow_free_light.h): equal to the
// reflection integral by brute-force quadrature, unbiased in whole frames with and without shadows,
// less noisy where nothing blocks the lamp, and the same bits for any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "leo/core/error.h"
#include "leo/core/rng.h"
#include "leo/render/path_tracer.h"
#include "leo/render/shadow_free_light.h"
#include "render_scene_helpers.h"

namespace leo::render {
namespace {
using testing::lambert;
using testing::lookingDown;
using testing::poseAt;
using testing::smallCamera;

MaterialDesc glossy(double alpha_u, double alpha_v) {
  MaterialDesc m;
  m.kind = MaterialDesc::Kind::kConductor;
  m.roughness_u = alpha_u, m.roughness_v = alpha_v;
  return m;
}

// 0.3 m panel 1 m up, tilted towards the origin, facing down.
PanelDesc tiltedPanel(double x_m) {
  PanelDesc p;
  p.world_from_light = poseAt({x_m, 0.0, 1.0}, Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix());
  p.emission = PanelEmission::luminance(3000.0);
  return p;
}

// ∫ f L cos θi over the panel by the midpoint rule on 512² cells of its area.
double quadratureLuminance(const Light& light, const PanelDesc& panel, const Material& m, const Eigen::Vector3d& p, const Eigen::Vector3d& wo_world) {
  constexpr int kCells = 512;
  const Frame3 frame = Frame3::fromNormal(Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d n_light = panel.world_from_light.linear().col(2);
  const double cell = panel.width_m * panel.height_m / (kCells * kCells);
  Rgb sum = Rgb::Zero();
  for (int i = 0; i < kCells; ++i)
    for (int j = 0; j < kCells; ++j) {
      const Eigen::Vector3d q = panel.world_from_light * Eigen::Vector3d(((i + 0.5) / kCells - 0.5) * panel.width_m, ((j + 0.5) / kCells - 0.5) * panel.height_m, 0.0);
      const Eigen::Vector3d d = q - p;
      const double r2 = d.squaredNorm();
      const Eigen::Vector3d wi = d / std::sqrt(r2);
      const double cos_l = -wi.dot(n_light);
      if (cos_l <= 0.0) continue;
      const Eigen::Vector3d wi_local = frame.toLocal(wi);
      sum += m.eval(frame.toLocal(wo_world), wi_local) * wi_local.z() * light.radiance(wi, q) * (cos_l * cell / r2);
    }
  return luminance(sum);
}

TEST(ShadowFreeLight, EqualsTheReflectionIntegralByQuadrature) {
  const PanelDesc panel = tiltedPanel(0.35);
  std::vector<std::unique_ptr<Light>> lights;
  lights.push_back(createPanel(panel));
  const Eigen::Vector3d p = Eigen::Vector3d::Zero();
  // Views whose mirror direction falls on the panel, on its edge, and beside it: the lobe inside,
  // half over and outside the panel.
  for (const double view_x : {-0.35, -0.5, -0.2}) {
    for (const auto& [au, av] : {std::pair{0.06, 0.12}, std::pair{0.3, 0.3}}) {
      const auto material = createMaterial(glossy(au, av));
      const Eigen::Vector3d wo_world = Eigen::Vector3d(view_x, 0.0, 1.0).normalized();
      const double exact = quadratureLuminance(*lights[0], panel, *material, p, wo_world);
      ShadowFreeVertex v{material.get(), Frame3::fromNormal(Eigen::Vector3d::UnitZ()), p, Eigen::Vector3d::UnitZ(), {}, Rgb::Ones()};
      v.wo = v.frame.toLocal(wo_world);
      // The mean over random shifts is the integral; one call is already close.
      RandomSequence rng(5, RngStream::kRender, 0, 0);
      double sum = 0.0, sum2 = 0.0;
      constexpr int kCalls = 400;
      for (int c = 0; c < kCalls; ++c) {
        const double y = luminance(shadowFreeSurfaceLight(lights, v, 16, {rng.uniform(), rng.uniform()}, {rng.uniform(), rng.uniform(), rng.uniform()}));
        sum += y, sum2 += y * y;
      }
      const double mean = sum / kCalls, sd = std::sqrt(std::max(0.0, sum2 / kCalls - mean * mean));
      ASSERT_GT(exact, 1.0) << view_x;
      EXPECT_NEAR(mean / exact, 1.0, 0.01) << "view x " << view_x << ", α " << au << " " << av;
      EXPECT_LT(sd / exact, 0.15) << "view x " << view_x << ", α " << au << " " << av;
    }
  }
}

// A glossy floor seen from 1.2 m up, reflecting a panel's edge; with a block that shadows part of
// the reflection, or a sheet under the panel that shadows all of it.
enum class Blocker { kNone, kBlock, kSheet };
Scene glossyFloorScene(Blocker blocker) {
  SceneDescription d;
  d.materials.push_back(glossy(0.08, 0.12));
  d.materials.push_back(lambert(0.3));
  d.shapes.push_back({"floor", makeRectangle(4, 4), 0, 1, ""});
  if (blocker == Blocker::kBlock) d.shapes.push_back({"block", transformed(makeBox({0.08, 0.08, 0.08}), poseAt({0.17, 0.03, 0.45})), 1, 2, ""});
  if (blocker == Blocker::kSheet) d.shapes.push_back({"sheet", transformed(makeRectangle(0.4, 0.6), poseAt({0.3, 0.0, 0.95})), 1, 3, ""});
  d.panels.push_back(tiltedPanel(0.3));
  return Scene(d);
}

double meanLuminance(const Frame& f) { return std::accumulate(f.luminance.begin(), f.luminance.end(), 0.0) / static_cast<double>(f.luminance.size()); }

RenderOptions withShadowFree(int samples_per_pixel, int glossy_samples) {
  RenderOptions o;
  o.sampler = SamplerKind::kSobol;
  o.light_sampling = LightSampling::kEstimated;
  o.samples_per_pixel = samples_per_pixel;
  o.glossy_light_samples = glossy_samples;
  return o;
}

// RMS of the log error over the pixels the reference shows lit.
double logRmsError(const Frame& f, const Frame& ref) {
  double sum = 0.0;
  int lit = 0;
  for (size_t i = 0; i < ref.luminance.size(); ++i) {
    if (ref.luminance[i] < 50.0f) continue;
    ++lit;
    sum += std::pow(std::log((static_cast<double>(f.luminance[i]) + 1.0) / (static_cast<double>(ref.luminance[i]) + 1.0)), 2);
  }
  EXPECT_GT(lit, 50);
  return std::sqrt(sum / std::max(1, lit));
}

TEST(ShadowFreeLight, FramesAreUnbiasedWhereABlockShadowsPartOfTheReflection) {
  const Scene scene = glossyFloorScene(Blocker::kBlock);
  const auto instant = scene.at({});
  const CameraModel cam = smallCamera();
  const Frame ref = renderFrame(*instant, cam, lookingDown(1.2), withShadowFree(1024, 0));
  const Frame with = renderFrame(*instant, cam, lookingDown(1.2), withShadowFree(256, 8));
  const Frame open = renderFrame(*glossyFloorScene(Blocker::kNone).at({}), cam, lookingDown(1.2), withShadowFree(64, 0));
  ASSERT_LT(meanLuminance(ref), 0.9 * meanLuminance(open));  // the block does shadow it
  EXPECT_NEAR(meanLuminance(with) / meanLuminance(ref), 1.0, 0.01);
  EXPECT_LT(logRmsError(with, ref), 0.05);
}

TEST(ShadowFreeLight, HalvesTheNoiseWhereNothingBlocksTheLamp) {
  const Scene scene = glossyFloorScene(Blocker::kNone);
  const auto instant = scene.at({});
  const CameraModel cam = smallCamera();
  const Frame ref = renderFrame(*instant, cam, lookingDown(1.2), withShadowFree(1024, 0));
  const Frame plain = renderFrame(*instant, cam, lookingDown(1.2), withShadowFree(4, 0));
  const Frame shadow_free = renderFrame(*instant, cam, lookingDown(1.2), withShadowFree(4, 8));
  EXPECT_LT(logRmsError(shadow_free, ref), 0.5 * logRmsError(plain, ref));
}

TEST(ShadowFreeLight, ALampShadowedEverywhereGivesWhatPlainSamplingGives) {
  // The corrections take back all the shadow-free light: what is left is what the sheet reflects.
  const Scene scene = glossyFloorScene(Blocker::kSheet);
  const auto instant = scene.at({});
  const CameraModel cam = smallCamera();
  const Frame plain = renderFrame(*instant, cam, lookingDown(1.2), withShadowFree(256, 0));
  const Frame with = renderFrame(*instant, cam, lookingDown(1.2), withShadowFree(256, 8));
  const Frame open = renderFrame(*glossyFloorScene(Blocker::kNone).at({}), cam, lookingDown(1.2), withShadowFree(64, 0));
  EXPECT_LT(meanLuminance(plain), 0.1 * meanLuminance(open));
  EXPECT_NEAR(meanLuminance(with), meanLuminance(plain), 0.01 * meanLuminance(open));
  for (float l : with.luminance) ASSERT_GE(l, 0.0f);
}

TEST(ShadowFreeLight, SameBitsForOneAndTwoThreads) {
  const Scene scene = glossyFloorScene(Blocker::kNone);
  RenderOptions o = withShadowFree(4, 8);
  o.adaptive.enabled = true;
  o.adaptive.min_samples_per_pixel = 2;
  o.adaptive.max_samples_per_pixel = 16;
  o.adaptive.target_log_error = 0.05;
  o.adaptive.log_floor_cd_m2 = 1.0;
  o.threads = 1;
  const Frame one = renderFrame(*scene.at({}), smallCamera(), lookingDown(1.2), o);
  o.threads = 2;
  const Frame two = renderFrame(*scene.at({}), smallCamera(), lookingDown(1.2), o);
  EXPECT_EQ(one.luminance, two.luminance);
  EXPECT_EQ(one.samples, two.samples);
}

TEST(ShadowFreeLight, SampleCountOutOfRangeIsRefused) {
  RenderOptions o;
  o.glossy_light_samples = -1;
  EXPECT_THROW(o.check(), OptionError);
  o.glossy_light_samples = 2000;
  EXPECT_THROW(o.check(), OptionError);
}

}  // namespace
}  // namespace leo::render
