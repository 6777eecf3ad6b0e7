// The wavefront: a path traced among others gives bit for bit what it gives alone, whatever the
// sampler, light sampling and diffuse-filter split, and streams of axis-aligned rays finish.
#include "leo/render/path_batch.h"

#include <gtest/gtest.h>

#include "render_scene_helpers.h"

namespace leo::render {
namespace {

using testing::lookingDown;
using testing::smallBench;
using testing::smallCamera;

struct Case {
  SamplerKind sampler;
  LightSampling lights;
  bool split;
};

class PathBatchTest : public ::testing::TestWithParam<Case> {};

TEST_P(PathBatchTest, APathAmongOthersGivesWhatItGivesAlone) {
  const Scene scene(smallBench());
  const auto instant = scene.at({});
  const CameraModel camera = smallCamera();
  const Eigen::Isometry3d world_from_cam = lookingDown(1.2);
  RenderOptions o;
  o.sampler = GetParam().sampler;
  o.light_sampling = GetParam().lights;
  o.max_depth = 5;
  o.roulette_start_depth = 2;  // paths of every length in one batch
  constexpr int kPaths = 300;
  std::vector<Eigen::Vector3d> dirs;
  RandomSequence rng(7, RngStream::kTest);
  for (int k = 0; k < kPaths; ++k)
    dirs.push_back(world_from_cam.linear() * camera.rayDirection({rng.uniform(0.0, camera.width()), rng.uniform(0.0, camera.height())}));

  PathBatch batch(*instant, o, nullptr, GetParam().split);
  for (int k = 0; k < kPaths; ++k) batch.add(world_from_cam.translation(), dirs[k], 0.0, PathSampler(o.sampler, o.seed, 11, k));
  batch.run();
  std::uint64_t rays_alone = 0;
  int lit = 0;
  for (int k = 0; k < kPaths; ++k) {
    PathSampler sampler(o.sampler, o.seed, 11, k);
    PathEstimate parts;
    const Rgb alone = tracePath(*instant, world_from_cam.translation(), dirs[k], o, sampler, &rays_alone, 0.0, nullptr, nullptr,
                                GetParam().split ? &parts : nullptr);
    const PathResult& r = batch.results()[static_cast<size_t>(k)];
    ASSERT_TRUE((r.radiance == alone).all()) << "path " << k << ": " << r.radiance.transpose() << " vs " << alone.transpose();
    if (GetParam().split) {
      EXPECT_EQ(r.parts.split, parts.split) << k;
      EXPECT_TRUE((r.parts.incident == parts.incident).all()) << k;
      EXPECT_EQ(r.parts.first_surface, parts.first_surface) << k;
    }
    lit += (alone > 0.0).any();
  }
  EXPECT_EQ(batch.raysTraced(), rays_alone);
  EXPECT_GT(lit, kPaths / 2);  // the case is not trivially black
}

INSTANTIATE_TEST_SUITE_P(EveryPathVariant, PathBatchTest,
                         ::testing::Values(Case{SamplerKind::kIndependent, LightSampling::kPower, false},
                                           Case{SamplerKind::kSobol, LightSampling::kAll, false},
                                           Case{SamplerKind::kSobol, LightSampling::kAllAtFirstVertex, false},
                                           Case{SamplerKind::kSobol, LightSampling::kEstimated, true},
                                           Case{SamplerKind::kIndependent, LightSampling::kEstimated, false}));

// Rays along the axes have zero direction components, which Embree's shared (frustum) traversal
// must not choke on: a stream of them comes back with the hits single rays find.
TEST(PathBatch, AxisAlignedCameraRaysFindWhatSingleRaysFind) {
  const Scene scene(smallBench());
  const auto instant = scene.at({});
  std::vector<RTCRayHit> stream;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> rays;
  for (double x : {-0.1, 0.0, 0.1})
    for (const Eigen::Vector3d& d :
         {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 0, 1)}) {
      rays.emplace_back(Eigen::Vector3d(x, 0.02, 0.8), d);
      stream.push_back(embreeRay(rays.back().first, d, std::numeric_limits<double>::infinity(), 0.0));
    }
  instant->intersect(stream.data(), stream.size(), true);
  int hits = 0;
  for (size_t k = 0; k < rays.size(); ++k) {
    const auto single = instant->intersect(rays[k].first, rays[k].second, std::numeric_limits<double>::infinity());
    const auto streamed = instant->surfaceHit(stream[k], rays[k].first, rays[k].second, 0.0);
    ASSERT_EQ(single.has_value(), streamed.has_value()) << k;
    if (!single) continue;
    ++hits;
    EXPECT_EQ(single->shape, streamed->shape) << k;
    EXPECT_NEAR(single->t, streamed->t, 1e-6) << k;
  }
  EXPECT_GE(hits, 3);  // the floor below every origin
}

}  // namespace
}  // namespace leo::render
