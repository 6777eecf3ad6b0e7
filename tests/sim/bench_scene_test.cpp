// The bench's lights deliver what the scene file states, measured as a photometer would: a white
// Lambertian probe at the work area (L = E/π for ρ = 1), the mock-up moved out of the way.
#include "leo/sim/bench_scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "leo/render/path_tracer.h"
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
  const auto instant = scene.at({{"mockup", away}});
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
  for (std::uint32_t id : {kRoom, kTable, kMockupBody, kPortBody, kRing, kMarkers}) EXPECT_TRUE(ids.count(id)) << id;
}

}  // namespace
}  // namespace leo::sim
