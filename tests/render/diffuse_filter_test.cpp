// The diffuse filter (diffuse_filter.h) averages only the light a diffuse surface receives from
// other surfaces, only over pixels of the same flat piece, and changes nothing else: the average of
// a frame is the unfiltered one's, its noise is lower, a frame with no indirect light is the
// unfiltered frame bit for bit, and it is the same for any thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "leo/render/diffuse_filter.h"
#include "leo/render/path_tracer.h"
#include "render_scene_helpers.h"

namespace leo::render {
namespace {
using testing::lambert;
using testing::lookingDown;
using testing::poseAt;
using testing::smallCamera;

TEST(DiffuseFilter, AveragesEachSurfaceOverItsOwnPixelsWeightedBySampleCount) {
  // Two surfaces side by side, columns 0-2 and 3-5; one pixel of the first has two samples.
  const int w = 6, h = 3;
  std::vector<Rgb> sum(w * h, Rgb::Zero());
  std::vector<float> count(w * h, 1.0f);
  std::vector<std::int64_t> key(w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y * w + x);
      key[i] = x < 3 ? 7 : 9;
      sum[i] = Rgb::Constant(x < 3 ? 1.0 : 10.0);
    }
  sum[7] = Rgb::Constant(4.0), count[7] = 2.0f;  // (1, 1): two samples of mean 2
  key[17] = -1;                                  // (5, 2): not a diffuse surface
  const std::vector<Rgb> mean = filterIncidentRadiance(w, h, sum, count, key, 1);
  // (0, 0) sees (0..1, 0..1): samples 1, 1, 1 and the two of (1, 1): (1 + 1 + 1 + 4) / 5.
  EXPECT_DOUBLE_EQ(mean[0].x(), 7.0 / 5.0);
  // The second surface never sees the first, and keeps its constant exactly.
  for (int y = 0; y < h; ++y)
    for (int x = 3; x < w; ++x) {
      const size_t i = static_cast<size_t>(y * w + x);
      if (key[i] < 0) continue;
      EXPECT_DOUBLE_EQ(mean[i].y(), 10.0) << x << "," << y;
    }
  EXPECT_TRUE((mean[17] == 0.0).all());
}

TEST(DiffuseFilter, SurfaceKeysSeparateShapesAndFaces) {
  const Eigen::Vector3d up(0, 0, 1), side(1, 0, 0), tilted = Eigen::Vector3d(0.0, 0.5, 1.0).normalized();
  EXPECT_EQ(diffuseSurfaceKey(3, up), diffuseSurfaceKey(3, up));
  EXPECT_NE(diffuseSurfaceKey(3, up), diffuseSurfaceKey(4, up));
  EXPECT_NE(diffuseSurfaceKey(3, up), diffuseSurfaceKey(3, side));
  EXPECT_NE(diffuseSurfaceKey(3, up), diffuseSurfaceKey(3, tilted));
  EXPECT_EQ(diffuseSurfaceKey(-1, up), -1);
}

// A sunlit floor beside a white wall: the floor's light from the wall is indirect and smooth. The
// optional black post casts a sharp sun shadow and reflects nothing.
SceneDescription floorBesideWall(bool wall) {
  SceneDescription d;
  d.materials.push_back(lambert(0.4));
  d.materials.push_back(lambert(0.8));
  d.materials.push_back(lambert(0.0));
  d.shapes.push_back({"floor", transformed(makeRectangle(4, 4), poseAt({0, 0, -0.3})), 0, 1, ""});
  if (wall)
    d.shapes.push_back({"wall",
                        transformed(makeRectangle(1.5, 3),
                                    poseAt({0.9, 0, 0.45}, Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix())),
                        1, 2, ""});
  d.shapes.push_back({"post", transformed(makeBox({0.1, 0.1, 0.6}), poseAt({-0.2, 0.1, 0.0})), 2, 3, ""});
  SunDesc sun;
  sun.direction_to_sun_world = Eigen::Vector3d(-0.6, 0.2, 1.0);
  d.suns.push_back(sun);
  return d;
}

RenderOptions options(int spp, int radius_px, int threads = 0) {
  RenderOptions o;
  o.samples_per_pixel = spp;
  o.sampler = SamplerKind::kSobol;
  o.max_depth = 4;
  o.diffuse_filter_radius_px = radius_px;
  o.threads = threads;
  return o;
}

double mean(const std::vector<float>& v) {
  double s = 0.0;
  for (float x : v) s += static_cast<double>(x);
  return s / static_cast<double>(v.size());
}

// RMS of ln(Y + 1 cd/m²) against the reference's.
double logRmsError(const Frame& f, const Frame& reference) {
  double s = 0.0;
  for (size_t i = 0; i < f.luminance.size(); ++i)
    s += std::pow(std::log(static_cast<double>(f.luminance[i]) + 1.0) - std::log(static_cast<double>(reference.luminance[i]) + 1.0), 2);
  return std::sqrt(s / static_cast<double>(f.luminance.size()));
}

TEST(DiffuseFilter, KeepsTheFrameMeanAndCutsTheIndirectNoise) {
  const Scene scene(floorBesideWall(true));
  const auto instant = scene.at({});
  const CameraModel cam = smallCamera();
  const Frame reference = renderFrame(*instant, cam, lookingDown(1.2), options(1024, 0));
  const Frame plain = renderFrame(*instant, cam, lookingDown(1.2), options(4, 0));
  const Frame filtered = renderFrame(*instant, cam, lookingDown(1.2), options(4, 4));
  // The wall's light is a sizeable share of the floor's (the test would prove nothing otherwise).
  const Scene no_wall(floorBesideWall(false));
  const Frame direct_only = renderFrame(*no_wall.at({}), cam, lookingDown(1.2), options(64, 0));
  ASSERT_GT(mean(reference.luminance), 1.1 * mean(direct_only.luminance));

  EXPECT_NEAR(mean(filtered.luminance), mean(reference.luminance), 0.01 * mean(reference.luminance));
  auto rmsError = [&](const Frame& f) { return logRmsError(f, reference); };
  EXPECT_LT(rmsError(filtered), 0.5 * rmsError(plain)) << "plain " << rmsError(plain) << ", filtered " << rmsError(filtered);
}

TEST(DiffuseFilter, SmoothsAWidePanelsPenumbraAndKeepsItsLight) {
  // A floor under a 1 m panel, and the camera over the soft shadow of a post beside its view: every
  // pixel's light is the panel's (the post is black, so there is no indirect light); four shadow
  // rays a pixel leave the penumbra in steps, the filter does not, and the floor's mean is the panel's.
  SceneDescription d;
  d.materials.push_back(lambert(0.4));
  d.materials.push_back(lambert(0.0));
  d.shapes.push_back({"floor", transformed(makeRectangle(4, 4), poseAt({0, 0, -0.3})), 0, 1, ""});
  d.shapes.push_back({"post", transformed(makeBox({0.1, 0.1, 0.3}), poseAt({-0.1, 0.05, -0.1})), 1, 2, ""});
  PanelDesc panel;
  panel.world_from_light = poseAt({0.2, 0.0, 0.6}, Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix());
  panel.width_m = panel.height_m = 1.0;
  panel.emission = PanelEmission::luminance(3000);
  d.panels.push_back(panel);
  const Scene scene(d);
  const auto instant = scene.at({});
  const CameraModel cam = smallCamera();
  const Eigen::Isometry3d overThePenumbra = poseAt({-0.3, 0.05, 0.5}, Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix());
  const Frame reference = renderFrame(*instant, cam, overThePenumbra, options(1024, 0));
  const Frame plain = renderFrame(*instant, cam, overThePenumbra, options(4, 0));
  const Frame filtered = renderFrame(*instant, cam, overThePenumbra, options(4, 3));
  ASSERT_TRUE(std::all_of(reference.object_id.begin(), reference.object_id.end(), [](std::uint32_t id) { return id == 1; }));  // floor only
  EXPECT_NEAR(mean(filtered.luminance), mean(reference.luminance), 0.01 * mean(reference.luminance));
  auto rmsError = [&](const Frame& f) { return logRmsError(f, reference); };
  EXPECT_LT(rmsError(filtered), 0.5 * rmsError(plain)) << "plain " << rmsError(plain) << ", filtered " << rmsError(filtered);
}

TEST(DiffuseFilter, TracingAShareOfTheIndirectPathsKeepsTheMeanAndSavesRays) {
  const Scene scene(floorBesideWall(true));
  const auto instant = scene.at({});
  const CameraModel cam = smallCamera();
  const Frame reference = renderFrame(*instant, cam, lookingDown(1.2), options(1024, 0));
  const Frame all_paths = renderFrame(*instant, cam, lookingDown(1.2), options(4, 4));
  RenderOptions quarter = options(4, 4);
  quarter.diffuse_filter_path_share = 0.25;
  const Frame some_paths = renderFrame(*instant, cam, lookingDown(1.2), quarter);
  EXPECT_NEAR(mean(some_paths.luminance), mean(reference.luminance), 0.015 * mean(reference.luminance));
  EXPECT_LT(static_cast<double>(some_paths.rays_traced), 0.8 * static_cast<double>(all_paths.rays_traced));
  quarter.diffuse_filter_path_share = 0.0;
  EXPECT_THROW(quarter.check(), std::exception);
}

TEST(DiffuseFilter, LeavesAFrameWithoutIndirectLightBitIdenticalAndIsThreadCountFree) {
  // Only the sun and a black post: nothing reaches the floor by way of another surface, so the
  // filter has nothing to average and the post's sharp shadow must come out exactly as before.
  const Scene scene(floorBesideWall(false));
  const auto instant = scene.at({});
  const CameraModel cam = smallCamera();
  const Frame plain = renderFrame(*instant, cam, lookingDown(1.2), options(4, 0));
  const Frame filtered = renderFrame(*instant, cam, lookingDown(1.2), options(4, 6));
  ASSERT_EQ(plain.rgb.size(), filtered.rgb.size());
  EXPECT_EQ(std::memcmp(plain.rgb.data(), filtered.rgb.data(), plain.rgb.size() * sizeof(float)), 0);

  const Scene lit(floorBesideWall(true));
  const Frame one = renderFrame(*lit.at({}), cam, lookingDown(1.2), options(4, 4, 1));
  const Frame two = renderFrame(*lit.at({}), cam, lookingDown(1.2), options(4, 4, 2));
  EXPECT_EQ(std::memcmp(one.rgb.data(), two.rgb.data(), one.rgb.size() * sizeof(float)), 0);
}

TEST(DiffuseFilter, RejectsARadiusOutOfRange) {
  RenderOptions o;
  o.diffuse_filter_radius_px = -1;
  try {
    o.check();
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("diffuse_filter_radius_px"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace leo::render
