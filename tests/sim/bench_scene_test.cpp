// The bench's lights deliver what the scene file states, measured as a photometer would: a white
// Lambertian probe at the work area (L = E/π for ρ = 1), the mock-up moved out of the way.
#include "leo/sim/bench_scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "leo/render/path_tracer.h"
#include "leo/sim/ring_truth.h"
#include "leo/sim/scenario.h"

namespace leo::sim {
namespace {
namespace fs = std::filesystem;

double probeIlluminance(const Scenario& s, const Eigen::Vector3d& normal_world, int paths) {
  render::SceneDescription d = buildBenchScene(s.bench, s.lighting, s.look);
  render::MaterialDesc white;
  white.albedo = render::Rgb::Ones();
  d.materials.push_back(white);
  Eigen::Isometry3d probe = Eigen::Isometry3d::Identity();
  probe.translation() = s.lighting.work_area_world;
  probe.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), normal_world.normalized()).toRotationMatrix();
  d.shapes.push_back({"probe", render::transformed(render::makeRectangle(0.02, 0.02), probe), static_cast<int>(d.materials.size() - 1), 99, ""});
  const render::Scene scene(std::move(d));
  Eigen::Isometry3d away = Eigen::Isometry3d::Identity();
  away.translation() = Eigen::Vector3d(2.5, 2.5, 2.0);  // the mock-up parked in a corner
  render::GroupPoses parked;  // the mock-up and the arm that holds it, all out of the way
  for (const auto& g : scene.groups())
    if (!g.empty()) parked[g] = away;  // "" is the static room, probe included
  const auto instant = scene.at(parked);
  const Eigen::Vector3d eye = s.lighting.work_area_world + 0.05 * normal_world.normalized() + Eigen::Vector3d(0.0, 0.0, 0.01);
  render::RenderOptions o;
  render::Rgb sum = render::Rgb::Zero();
  for (int i = 0; i < paths; ++i) sum += render::tracePath(*instant, eye, s.lighting.work_area_world - eye, o, 0, static_cast<std::uint64_t>(i));
  return M_PI * render::luminance(sum / paths);
}

TEST(BenchScene, SunPresetGives130KiloluxAtTheWorkArea) {
  const Scenario s = loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "configs/presets/lighting/sun_only.yaml");
  ASSERT_TRUE(s.lighting.sun);
  const double e = probeIlluminance(s, s.lighting.sun->direction_to_sun_world, 4000);
  // Direct sun plus what the 4 % black room sends back.
  EXPECT_NEAR(e / 130000.0, 1.0, 0.01) << e;
}

TEST(BenchScene, EarthshinePanelsGive8178LuxAtTheWorkArea) {
  const Scenario s = loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "configs/presets/lighting/colocated_earthshine.yaml");
  ASSERT_EQ(s.lighting.earthshine.size(), 3u);
  Scenario earthshine_only = s;
  earthshine_only.lighting.colocated.reset();
  const Eigen::Vector3d towards_camera = (s.bench.world_from_cam.translation() - s.lighting.work_area_world).normalized();
  const double e = probeIlluminance(earthshine_only, towards_camera, 60000);
  EXPECT_NEAR(e / 8178.0, 1.0, 0.01) << e;
}

TEST(BenchScene, PresetsSwitchLightsAndEveryPartIsThere) {
  const Scenario none = loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "configs/presets/lighting/no_light.yaml");
  EXPECT_FALSE(none.lighting.sun);
  EXPECT_TRUE(none.lighting.earthshine.empty());
  EXPECT_FALSE(none.lighting.colocated);
  const render::SceneDescription d = buildBenchScene(none.bench, none.lighting, none.look);
  std::set<std::uint32_t> ids;
  for (const auto& shape : d.shapes) ids.insert(shape.object_id);
  for (std::uint32_t id : {kRoom, kTable, kMockupBody, kPortBody, kRing, kMarkers, kRobot}) EXPECT_TRUE(ids.count(id)) << id;
}

TEST(BenchScene, MockupWithoutThePortHasNoRingAndItsTruthSaysSo) {
  const Scenario s = loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "configs/scenarios/no_port.yaml");
  EXPECT_FALSE(s.bench.port.present);
  std::set<std::uint32_t> ids;
  for (const auto& shape : buildBenchScene(s.bench, s.lighting, s.look).shapes) ids.insert(shape.object_id);
  for (std::uint32_t id : {kPortBody, kRing, kMarkers}) EXPECT_FALSE(ids.count(id)) << id;
  EXPECT_TRUE(ids.count(kMockupBody));
  const render::CameraModel camera(s.bench.camera);
  const RingTruth truth = computeRingTruth(camera, s.camFromRingAt(0.5), s.bench.port);
  EXPECT_FALSE(truth.visible);
  EXPECT_FALSE(truth.ellipse_valid);
  EXPECT_EQ(cv::countNonZero(drawRingLabel(camera, s.camFromRingAt(0.5), s.bench.port, 3)), 0);
  EXPECT_EQ(cv::countNonZero(drawMarkerLabel(camera, s.camFromRingAt(0.5), s.bench.port)), 0);
}

TEST(BenchScene, ArmLinksJoinTheForwardKinematicsJointFrames) {
  // Each link's boxes, placed by benchGroupPoses, reach from joint frame i-1 to joint frame i.
  const Scenario s = loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "configs/scenarios/fly_around.yaml");
  const Joints q = s.jointsAt(2.0);
  const render::SceneDescription d = buildBenchScene(s.bench, s.lighting, s.look);
  const render::GroupPoses poses = benchGroupPoses(s.bench, q);
  const auto links = Ur5e::baseFromLinks(q);
  for (int i = 1; i <= 6; ++i) {
    const std::string group = "ur5e_link" + std::to_string(i);
    const Eigen::Vector3d from = (s.bench.world_from_base * links[static_cast<size_t>(i - 1)]).translation();
    const Eigen::Vector3d to = (s.bench.world_from_base * links[static_cast<size_t>(i)]).translation();
    double near_from = 1e9, near_to = 1e9;
    for (const auto& shape : d.shapes) {
      if (shape.group != group) continue;
      for (const auto& v : shape.mesh.positions) {
        const Eigen::Vector3d w = poses.at(group) * v.cast<double>();
        near_from = std::min(near_from, (w - from).norm());
        near_to = std::min(near_to, (w - to).norm());
      }
    }
    // Box corners sit within √3 · half the thickness (≤ 0.087 m) of a segment's end.
    EXPECT_LT(near_from, 0.09) << group;
    EXPECT_LT(near_to, 0.09) << group;
  }
}

TEST(BenchScene, RingMeshProjectsOntoTheGroundTruthAnnulus) {
  // The ring in the rendered object ids against the analytic image of the annulus between the
  // port's inner and outer radii (the ground truth's parameters), at the fly-around's 0.6 m.
  const Scenario s = loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "configs/scenarios/fly_around.yaml");
  const double t = 3.0;
  const Eigen::Isometry3d cam_from_ring = s.camFromRingAt(t);
  ASSERT_NEAR(cam_from_ring.translation().norm(), 0.6, 0.05);
  const render::Scene scene(buildBenchScene(s.bench, s.lighting, s.look));
  const render::CameraModel camera(s.bench.camera);
  render::RenderOptions o;
  o.samples_per_pixel = 1;
  o.max_depth = 1;
  const render::Frame f = render::renderFrame(*scene.at(s.groupPosesAt(t)), camera, s.bench.world_from_cam, o);
  const detect::Conic outer = circleImageConic(camera.K(), cam_from_ring, s.bench.port.outerRadius());
  const detect::Conic inner = circleImageConic(camera.K(), cam_from_ring, s.bench.port.innerRadius());
  auto inside = [](const detect::Conic& c, const Eigen::Vector2d& p) {
    const Eigen::Vector3d h(p.x(), p.y(), 1.0);
    const Eigen::Vector3d centre_h = c.inverse().col(2);  // the pole of the line at infinity: the centre
    return (h.dot(c * h) > 0) == (centre_h.dot(c * centre_h) / (centre_h.z() * centre_h.z()) > 0);
  };
  int both = 0, either = 0;
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      const Eigen::Vector2d p = camera.undistortPixel({x, y});
      const bool analytic = inside(outer, p) && !inside(inner, p);
      const bool rendered = f.object_id[f.index(x, y)] == kRing;
      both += analytic && rendered;
      either += analytic || rendered;
    }
  ASSERT_GT(either, 50);
  EXPECT_GT(static_cast<double>(both) / either, 0.9) << both << " / " << either;
}

}  // namespace
}  // namespace leo::sim
