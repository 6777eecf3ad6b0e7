// The renderer against analytic photometry (REFERENCE.md): a Lambertian surface under the 130 klx sun,
// a panel stated in lux, a mirror seeing the sun's disk, the inverse-square law, and a furnace.
#include "leo/render/path_tracer.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <Eigen/Geometry>

#include "render_scene_helpers.h"

namespace leo::render {
namespace {
using testing::lambert;
using testing::lookingDown;
using testing::meanRadiance;
using testing::poseAt;
using testing::smallBench;
using testing::smallCamera;

SceneDescription sunlitPlane(double albedo, double diameter_deg) {
  SceneDescription d;
  d.materials.push_back(lambert(albedo));
  d.shapes.push_back({"plane", makeRectangle(20.0, 20.0), 0, 1, ""});
  SunDesc sun;
  sun.direction_to_sun_world = Eigen::Vector3d::UnitZ();
  sun.illuminance_lux = 130000.0;
  sun.angular_diameter_deg = diameter_deg;
  d.suns.push_back(sun);
  return d;
}

TEST(PathTracer, LambertianPlaneUnderTheSunHasRhoEOverPi) {
  // ρ = 0.5 at 130 klx: L = ρE/π = 20,690 cd/m².
  const Eigen::Vector3d eye(0.3, 0.2, 1.0), at(0.0, 0.0, 0.0);
  const Scene cone(sunlitPlane(0.5, 0.533)), delta(sunlitPlane(0.5, 0.0));
  const double expected = 0.5 * 130000.0 / M_PI;
  const double l_cone = luminance(meanRadiance(*cone.at({}), eye, at - eye, 4000));
  const double l_delta = luminance(meanRadiance(*delta.at({}), eye, at - eye, 4000));
  EXPECT_NEAR(l_cone / expected, 1.0, 0.005);
  EXPECT_NEAR(l_delta / expected, 1.0, 0.005);
  EXPECT_NEAR(l_cone / l_delta, 1.0, 0.005);
  EXPECT_NEAR(expected, 20690.0, 1.0);
}

TEST(PathTracer, TintedPanelStatedInLuxGivesTheStatedIlluminance) {
  SceneDescription d;
  d.materials.push_back(lambert(1.0));
  d.shapes.push_back({"target", makeRectangle(4.0, 4.0), 0, 1, ""});
  PanelDesc panel;  // 0.6 m above, facing down, tilted 20°, off to one side
  panel.world_from_light = poseAt({0.2, 0.1, 0.6}, Eigen::AngleAxisd(M_PI - 0.35, Eigen::Vector3d::UnitX()).toRotationMatrix());
  panel.width_m = 0.3, panel.height_m = 0.2;
  panel.tint = Rgb(0.55, 0.75, 1.0);  // Earthshine blue
  panel.emission = PanelEmission::luminance(panelLuminanceForIlluminance(panel, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 8178.0));
  d.panels.push_back(panel);
  const Scene scene(d);
  const Eigen::Vector3d eye(-0.4, -0.3, 0.5);
  const Rgb l = meanRadiance(*scene.at({}), eye, -eye, 40000);
  EXPECT_NEAR(luminance(l) / (8178.0 / M_PI), 1.0, 0.005);  // 2603 cd/m² for ρ = 1
  EXPECT_GT(l[2], l[0]);                                    // and still blue
}

TEST(PathTracer, SmoothAluminiumMirrorShowsTheSunAtReflectanceTimesEOverOmega) {
  SceneDescription d;
  MaterialDesc al;
  al.kind = MaterialDesc::Kind::kConductor;
  al.metal = "Al";
  al.roughness_u = al.roughness_v = 0.0;
  d.materials.push_back(al);
  d.shapes.push_back({"mirror", makeRectangle(4.0, 4.0), 0, 1, ""});
  const double theta = 30.0 * M_PI / 180.0;
  SunDesc sun;
  sun.direction_to_sun_world = Eigen::Vector3d(std::sin(theta), 0.0, std::cos(theta));
  d.suns.push_back(sun);
  const Scene scene(d);
  // Look at the mirror along the sun's reflection.
  const Eigen::Vector3d view_dir(std::sin(theta), 0.0, -std::cos(theta));
  const Eigen::Vector3d eye = -0.5 * view_dir;
  const double l = luminance(meanRadiance(*scene.at({}), eye, view_dir, 16));
  Rgb n, k;
  metalIndex("Al", n, k);
  const double r = luminance(fresnelConductor(std::cos(theta), n, k));
  const double half = 0.5 * 0.533 * M_PI / 180.0;
  const double omega = 2.0 * M_PI * (1.0 - std::cos(half));
  EXPECT_NEAR(l / (r * 130000.0 / omega), 1.0, 0.01);
  EXPECT_NEAR(l, 1.91e9 * r, 0.02e9);
}

TEST(PathTracer, ColocatedLightFallsOffWithTheInverseSquare) {
  for (double distance : {0.5, 1.0, 2.0}) {
    SceneDescription d;
    d.materials.push_back(lambert(1.0));
    d.shapes.push_back({"target", makeRectangle(10.0, 10.0), 0, 1, ""});
    SpotDesc spot;  // 1 cm square looking down at the target
    spot.world_from_light = poseAt({0, 0, distance}, Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix());
    spot.width_m = spot.height_m = 0.01;
    spot.emission = {SpotEmission::Stated::kIntensity, 500.0};
    spot.beam_angle_deg = 90.0;
    d.spots.push_back(spot);
    const Scene scene(d);
    const Eigen::Vector3d eye(0.3, 0.0, 0.2);
    const double l = luminance(meanRadiance(*scene.at({}), eye, -eye, 4000));
    EXPECT_NEAR(l / (500.0 / (distance * distance) / M_PI), 1.0, 0.005) << distance << " m";
  }
}

TEST(PathTracer, WhiteFurnaceEnclosureConvergesToTheEmittedRadiance) {
  // Five ρ = 1 walls closed by an emitting ceiling: in equilibrium every wall shows the ceiling's
  // radiance, through any number of bounces.
  SceneDescription d;
  d.materials.push_back(lambert(1.0));
  const double s = 1.0;
  auto wall = [&](const Eigen::Vector3d& centre, const Eigen::Matrix3d& r) {
    d.shapes.push_back({"wall", transformed(makeRectangle(s, s), poseAt(centre, r)), 0, 1, ""});
  };
  using AA = Eigen::AngleAxisd;
  wall({0, 0, 0}, Eigen::Matrix3d::Identity());
  wall({0.5, 0, 0.5}, AA(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix());
  wall({-0.5, 0, 0.5}, AA(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix());
  wall({0, 0.5, 0.5}, AA(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix());
  wall({0, -0.5, 0.5}, AA(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix());
  PanelDesc ceiling;
  ceiling.world_from_light = poseAt({0, 0, 1.0}, AA(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix());
  ceiling.width_m = ceiling.height_m = s;
  ceiling.emission = PanelEmission::luminance(100.0);
  d.panels.push_back(ceiling);
  const Scene scene(d);
  RenderOptions opts;
  opts.max_depth = 400;
  const Eigen::Vector3d eye(0.1, 0.1, 0.6);
  for (const Eigen::Vector3d& target : {Eigen::Vector3d(0.2, -0.1, 0.0), Eigen::Vector3d(0.5, 0.2, 0.3)}) {
    const double l = luminance(meanRadiance(*scene.at({}), eye, target - eye, 20000, opts));
    EXPECT_NEAR(l / 100.0, 1.0, 0.02) << target.transpose();
  }
}

TEST(PathTracer, SameSeedIsBitIdenticalForOneOrTwoThreadsAndAcrossRenders) {
  const Scene scene(smallBench());
  const CameraModel cam = smallCamera();
  const Eigen::Isometry3d world_from_cam = lookingDown(1.2);
  RenderOptions o;
  o.samples_per_pixel = 4;
  o.threads = 1;
  const auto instant = scene.at({{"mockup", poseAt({0.02, 0, 0}, Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix())}});
  const Frame one = renderFrame(*instant, cam, world_from_cam, o);
  o.threads = 2;
  const Frame two = renderFrame(*instant, cam, world_from_cam, o);
  const Frame again = renderFrame(*instant, cam, world_from_cam, o);
  EXPECT_EQ(one.rgb, two.rgb);
  EXPECT_EQ(two.rgb, again.rgb);
  EXPECT_EQ(one.object_id, two.object_id);
  // The ring (id 3) and the box (id 2) are seen.
  EXPECT_NE(std::count(one.object_id.begin(), one.object_id.end(), 3u), 0);
  EXPECT_NE(std::count(one.object_id.begin(), one.object_id.end(), 2u), 0);
}

TEST(PathTracer, MotionAovIsTheProjectedVelocityOfWhatThePixelSees) {
  // The mock-up slides along world x at 0.2 m/s under a camera looking straight down: its image
  // moves at f · v / z px/s along u (camera x = world x here); the static floor does not move.
  const Scene scene(smallBench());
  const CameraModel cam = smallCamera();
  const Eigen::Isometry3d world_from_cam = lookingDown(1.2);
  RenderOptions o;
  o.samples_per_pixel = 1;
  const double dt = 1e-3, v = 0.2;
  const Frame f = renderFrame(*scene.at({}, {{"mockup", poseAt({v * dt, 0, 0})}}, dt), cam, world_from_cam, o);
  int mockup_pixels = 0;
  for (int y = 12; y < 24; ++y)
    for (int x = 16; x < 32; ++x) {
      const size_t i = f.index(x, y);
      if (f.object_id[i] == 1) {
        EXPECT_EQ(f.motion_px_s[2 * i], 0.0f);
        continue;
      }
      ++mockup_pixels;
      const double expected = cam.fx() * v / static_cast<double>(f.depth_m[i]);
      EXPECT_NEAR(f.motion_px_s[2 * i], expected, 0.02 * expected) << x << "," << y;
      EXPECT_NEAR(f.motion_px_s[2 * i + 1], 0.0, 0.02 * expected);
    }
  EXPECT_GT(mockup_pixels, 20);
  // Without motion the AOV is zero.
  const Frame still = renderFrame(*scene.at({}), cam, world_from_cam, o);
  EXPECT_TRUE(std::all_of(still.motion_px_s.begin(), still.motion_px_s.end(), [](float m) { return m == 0.0f; }));
}

TEST(PathTracer, MovingAGroupMovesItsImage) {
  const Scene scene(smallBench());
  const CameraModel cam = smallCamera();
  const Eigen::Isometry3d world_from_cam = lookingDown(1.2);
  RenderOptions o;
  o.samples_per_pixel = 1;
  const Frame a = renderFrame(*scene.at({}), cam, world_from_cam, o);
  const Frame b = renderFrame(*scene.at({{"mockup", poseAt({0.15, 0, 0})}}), cam, world_from_cam, o);
  EXPECT_NE(a.object_id, b.object_id);
  EXPECT_THROW(scene.at({{"no_such_group", poseAt({0, 0, 0})}}), std::invalid_argument);
}

}  // namespace
}  // namespace leo::render
