// Reusing still samples (static_sample_cache.h) must not change a frame by a bit: frame after frame
// of a moving mock-up, with every sampler, with a shutter, when a group that was still starts to
// move and when one jumps out of its box, the cached render equals the render from scratch; and it
// traces fewer rays, or it would not be worth having.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "leo/render/path_tracer.h"
#include "leo/render/static_sample_cache.h"
#include "render_scene_helpers.h"

namespace leo::render {
namespace {
using testing::lambert;
using testing::lookingDown;
using testing::poseAt;
using testing::smallBench;
using testing::smallCamera;

// The camera high enough to see floor around the mock-up (a fifth of the view).
constexpr double kHeight_m = 4.0;

// The small bench and a second moving group ("arm": a post beside the mock-up).
SceneDescription benchWithArm() {
  SceneDescription d = smallBench();
  d.materials.push_back(lambert(0.7));
  d.shapes.push_back({"post", transformed(makeBox({0.05, 0.05, 0.4}), poseAt({0.35, 0.1, -0.1})), 3, 4, "arm"});
  return d;
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expectSameFrame(const Frame& cached, const Frame& fresh, int k) {
  EXPECT_TRUE(sameBits(cached.rgb, fresh.rgb)) << "frame " << k;
  EXPECT_TRUE(sameBits(cached.luminance, fresh.luminance)) << "frame " << k;
  EXPECT_TRUE(sameBits(cached.samples, fresh.samples)) << "frame " << k;
  EXPECT_TRUE(sameBits(cached.depth_m, fresh.depth_m)) << "frame " << k;
  EXPECT_TRUE(sameBits(cached.object_id, fresh.object_id)) << "frame " << k;
}

struct Motion {
  // The mock-up drifts 1 mm and turns 0.2° a frame; the arm is still until frame 4, then moves; at
  // the last frame the mock-up jumps 10 cm, out of any box the cache gave it.
  static constexpr int kFrames = 10;
  static GroupPoses at(int k) {
    const double jump = k >= kFrames - 1 ? 0.1 : 0.0;
    GroupPoses p{
        {"mockup", poseAt({0.001 * k + jump, 0.0, 0.0}, Eigen::AngleAxisd(0.0035 * k, Eigen::Vector3d::UnitZ()).toRotationMatrix())}};
    p["arm"] = poseAt({k >= 4 ? 0.002 * (k - 3) : 0.0, 0.0, 0.0});
    return p;
  }
};

enum class Case { kIndependentGrid, kSobolAdaptive, kAllLights, kShutter, kDiffuseFilter };

RenderOptions optionsFor(Case c) {
  RenderOptions o;
  o.samples_per_pixel = 4;
  o.max_depth = 4;
  if (c == Case::kSobolAdaptive || c == Case::kShutter) {
    o.sampler = SamplerKind::kSobol;
    o.adaptive.enabled = true;
    o.adaptive.min_samples_per_pixel = 2;
    o.adaptive.max_samples_per_pixel = 16;
    o.adaptive.target_log_error = 0.05;
    o.adaptive.log_floor_cd_m2 = 1.0;
  }
  if (c == Case::kAllLights) o.light_sampling = LightSampling::kAll;
  if (c == Case::kDiffuseFilter) o.sampler = SamplerKind::kSobol, o.diffuse_filter_radius_px = 3;
  return o;
}

class StaticSampleCacheFrames : public ::testing::TestWithParam<Case> {};

TEST_P(StaticSampleCacheFrames, AreTheFramesRenderedFromScratchAndTraceFewerRays) {
  const Scene scene(benchWithArm());
  const CameraModel cam = smallCamera();
  const RenderOptions o = optionsFor(GetParam());
  const bool shutter = GetParam() == Case::kShutter;
  StaticSampleCache cache;
  std::uint64_t cached_rays = 0, fresh_rays = 0;
  for (int k = 0; k < Motion::kFrames; ++k) {
    const auto instant = shutter ? scene.during(Motion::at(k), Motion::at(k + 1), 1e-3) : scene.at(Motion::at(k));
    const Frame fresh = renderFrame(*instant, cam, lookingDown(kHeight_m), o);
    const Frame cached = renderFrame(*instant, cam, lookingDown(kHeight_m), o, &cache);
    expectSameFrame(cached, fresh, k);
    if (k > 0 && k < Motion::kFrames - 1) cached_rays += cached.rays_traced, fresh_rays += fresh.rays_traced;
  }
  // Key frames: the second (the first knows no motion), the arm starting, the jump; and any frame
  // whose mock-up outgrew its box. Between them a fifth to a half of the rays are saved here (a fifth of the
  // view is mock-up, and most paths off the floor pass near it).
  EXPECT_GE(cache.keyFrames(), 3u);
  EXPECT_LT(cache.keyFrames(), 9u);
  EXPECT_LT(static_cast<double>(cached_rays), 0.85 * static_cast<double>(fresh_rays));
}

std::string caseName(const ::testing::TestParamInfo<Case>& param) {
  static const char* const kNames[] = {"IndependentGrid", "SobolAdaptive", "AllLights", "Shutter", "DiffuseFilter"};
  return kNames[static_cast<int>(param.param)];
}
INSTANTIATE_TEST_SUITE_P(Samplers, StaticSampleCacheFrames,
                         ::testing::Values(Case::kIndependentGrid, Case::kSobolAdaptive, Case::kAllLights, Case::kShutter,
                                           Case::kDiffuseFilter),
                         caseName);

TEST(StaticSampleCache, ServesAStillSceneWholeFromTheKeyFrame) {
  // Nothing moves: the cache never learns of a moving group, so each frame after the first is
  // served whole from the key frame, and traces only the AOVs' centre rays.
  const Scene scene(benchWithArm());
  const CameraModel cam = smallCamera();
  const RenderOptions o = optionsFor(Case::kIndependentGrid);
  StaticSampleCache cache;
  const auto instant = scene.at(Motion::at(2));
  const Frame fresh = renderFrame(*instant, cam, lookingDown(kHeight_m), o);
  for (int k = 0; k < 3; ++k) {
    const Frame cached = renderFrame(*instant, cam, lookingDown(kHeight_m), o, &cache);
    expectSameFrame(cached, fresh, k);
    if (k == 2) {
      EXPECT_EQ(cached.rays_traced, fresh.luminance.size());
    }
  }
}

TEST(StaticSampleCache, ARestartedCacheGoesOnAsANewOneGivenTheFrameBefore) {
  // What a run does at each checkpoint and a resumed run at its start: the cache that rendered the
  // frames before and a new one, each restarted after frame 2, keep the same samples from frame 3
  // on. Each starts a key frame at once there (the poses before are known); the arm's start makes
  // frame 4 another, and frame 5 is served from it.
  const Scene scene(benchWithArm());
  const CameraModel cam = smallCamera();
  const RenderOptions o = optionsFor(Case::kSobolAdaptive);
  StaticSampleCache going_on, fresh_start;
  for (int k = 0; k < 3; ++k) renderFrame(*scene.at(Motion::at(k)), cam, lookingDown(kHeight_m), o, &going_on);
  const std::uint64_t key_frames_before = going_on.keyFrames();
  going_on.restartAfter(*scene.at(Motion::at(2)));
  fresh_start.restartAfter(*scene.at(Motion::at(2)));
  for (int k = 3; k < 6; ++k) {
    const auto instant = scene.at(Motion::at(k));
    const Frame a = renderFrame(*instant, cam, lookingDown(kHeight_m), o, &going_on);
    const Frame b = renderFrame(*instant, cam, lookingDown(kHeight_m), o, &fresh_start);
    expectSameFrame(a, b, k);
    EXPECT_EQ(a.rays_traced, b.rays_traced) << "frame " << k << ": the two caches kept other samples";
    if (k == 3) {
      EXPECT_EQ(going_on.keyFrames(), key_frames_before + 1);
      EXPECT_EQ(fresh_start.keyFrames(), 1u);
    }
    if (k == 5) {
      EXPECT_LT(static_cast<double>(b.rays_traced),
                0.85 * static_cast<double>(renderFrame(*instant, cam, lookingDown(kHeight_m), o).rays_traced));
    }
  }
}

TEST(StaticSampleCache, RayAgainstTheMovingGroupsBoxes) {
  const Scene scene(benchWithArm());
  StaticSampleCache cache;
  const auto still = scene.at(Motion::at(0));
  const auto moved = scene.at(Motion::at(1));
  cache.prepare(*still, 4);
  EXPECT_FALSE(cache.rayAvoidsMovingGroups({0, 0, 1}, {0, 0, -1}, 10.0));  // nothing known yet: nothing is still
  cache.prepare(*moved, 4);
  // The mock-up's box (±0.15 m, grown by 5 mm and 8 steps of 1 mm); the arm did not move.
  EXPECT_FALSE(cache.rayAvoidsMovingGroups({0, 0, 1}, {0, 0, -1}, 10.0));      // straight through it
  EXPECT_TRUE(cache.rayAvoidsMovingGroups({0, 0, 1}, {0, 0, -1}, 0.8));        // stops above it
  EXPECT_TRUE(cache.rayAvoidsMovingGroups({0.5, 0, 1}, {0, 0, -1}, 10.0));     // beside it
  EXPECT_TRUE(cache.rayAvoidsMovingGroups({0.35, 0.1, 1}, {0, 0, -1}, 10.0));  // onto the still arm
  EXPECT_FALSE(cache.rayAvoidsMovingGroups({1, 0, 0.0}, {-1, 0, 0}, std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(cache.groupIsStill(2));  // "arm" (groups: "", mockup, arm)
  EXPECT_FALSE(cache.groupIsStill(1));
}

}  // namespace
}  // namespace leo::render
