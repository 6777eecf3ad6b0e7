// The bench's lights deliver what the scene file states, measured as a photometer would: a white
// Lambertian probe at the work area (L = E/π for ρ = 1), the mock-up moved out of the way.
#include "leo/sim/bench/bench_scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <set>

#include "leo/core/error.h"
#include "leo/render/path_tracer.h"
#include "leo/sim/truth/ring_truth.h"
#include "leo/sim/config/scenario.h"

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
  d.shapes.push_back(
      {"probe", render::transformed(render::makeRectangle(0.02, 0.02), probe), static_cast<int>(d.materials.size() - 1), 99, ""});
  const render::Scene scene(std::move(d));
  Eigen::Isometry3d away = Eigen::Isometry3d::Identity();
  away.translation() = Eigen::Vector3d(2.5, 2.5, 2.0);  // the mock-up parked in a corner
  render::GroupPoses parked;                            // the mock-up and the arm that holds it, all out of the way
  for (const auto& g : scene.groups())
    if (!g.empty()) parked[g] = away;  // "" is the static room, probe included
  const auto instant = scene.at(parked);
  const Eigen::Vector3d eye = s.lighting.work_area_world + 0.05 * normal_world.normalized() + Eigen::Vector3d(0.0, 0.0, 0.01);
  render::RenderOptions o;
  render::Rgb sum = render::Rgb::Zero();
  for (int i = 0; i < paths; ++i)
    sum += render::tracePath(*instant, eye, s.lighting.work_area_world - eye, o, 0, static_cast<std::uint64_t>(i));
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

TEST(BenchScene, LampBodiesAndPanelHousingsSitBehindTheirEmitters) {
  const Scenario s = loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "configs/scenarios/default.yaml");
  const render::SceneDescription d = buildBenchScene(s.bench, s.lighting, s.look);
  std::vector<const render::ShapeDesc*> housings;
  for (const auto& shape : d.shapes)
    if (shape.object_id == kLampHousing) housings.push_back(&shape);
  ASSERT_EQ(housings.size(), 1 + s.lighting.earthshine.size());
  // Every housing vertex is on the far side of its emitter's plane, seen from the work area.
  const render::SunDesc& sun = *s.lighting.sun;
  const Eigen::Vector3d to_sun = sun.direction_to_sun_world.normalized();
  for (const auto& v : housings[0]->mesh.positions)
    EXPECT_GT((v.cast<double>() - sun.aperture_target).dot(to_sun), sun.aperture_distance_m);
  for (size_t i = 0; i < s.lighting.earthshine.size(); ++i) {
    const render::PanelDesc& p = s.lighting.earthshine[i].panel;
    for (const auto& v : housings[1 + i]->mesh.positions) EXPECT_LT((p.world_from_light.inverse() * v.cast<double>()).z(), 0.0);
  }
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

TEST(BenchScene, AssetWithItsOwnPortReplacesTheProceduralOneAndPortlessDropsIt) {
  const Scenario s = loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "configs/scenarios/crinkled_mylar.yaml");
  int rings = 0, markers = 0;
  for (const auto& shape : buildBenchScene(s.bench, s.lighting, s.look).shapes) {
    rings += shape.object_id == kRing;
    markers += shape.object_id == kMarkers;
  }
  EXPECT_EQ(rings, 1);
  EXPECT_EQ(markers, 3);
  Scenario portless = s;
  portless.bench.port.present = false;
  for (const auto& shape : buildBenchScene(portless.bench, portless.lighting, portless.look).shapes)
    EXPECT_TRUE(shape.object_id != kRing && shape.object_id != kMarkers && shape.object_id != kPortBody) << shape.name;
}

TEST(BenchScene, AugmentationPanelsGoAroundThePortOrReplaceTheMylar) {
  const fs::path presets = fs::path(LEOSIM_SOURCE_DIR) / "configs/presets/augmentation";
  int files = 0;
  const fs::path combined = fs::temp_directory_path() / ("leosim-aug-" + std::to_string(::getpid()) + ".yaml");
  for (const auto& e : fs::directory_iterator(presets)) {
    ++files;
    std::ofstream(combined) << "extends: [" << (fs::path(LEOSIM_SOURCE_DIR) / "configs/scenarios/default.yaml").string() << ", "
                            << e.path().string() << "]\n";
    const Scenario s = loadScenario(combined);
    EXPECT_TRUE(s.lighting.sun) << "the scenario's lighting survives the preset";
    const render::SceneDescription d = buildBenchScene(s.bench, s.lighting, s.look);
    const Augmentation& a = s.look.augmentation;
    EXPECT_EQ(a.panel, e.path().stem().string());
    std::vector<const render::ShapeDesc*> patches;
    for (const auto& shape : d.shapes)
      if (shape.name.rfind("augmentation_", 0) == 0) patches.push_back(&shape);
    if (a.placement == Augmentation::Placement::kAroundPort) {
      // Three patches on the mock-up (its RoI), between the markers, clear of the ring.
      ASSERT_EQ(patches.size(), 3u) << a.panel;
      for (const auto* p : patches) {
        EXPECT_EQ(p->object_id, kMockupBody);
        EXPECT_EQ(p->group, "mockup");
        EXPECT_EQ(d.materials[static_cast<size_t>(p->material)].name, a.panel);
        Eigen::Vector3f c = Eigen::Vector3f::Zero();
        for (const auto& v : p->mesh.positions) c += v / 4.0f;
        EXPECT_NEAR(c.head<2>().norm(), a.patch_radius_m, 1e-5);
        EXPECT_GT(static_cast<double>(c.head<2>().norm()) - 0.5 * std::sqrt(2.0) * a.patch_size_m, s.bench.port.outerRadius());
      }
    } else {
      EXPECT_TRUE(patches.empty());
      EXPECT_EQ(d.materials[2].name, a.panel);  // where the foil was
    }
    EXPECT_TRUE(d.materials[2].hasTextures() || a.placement == Augmentation::Placement::kAroundPort);
    // The textures load and the scene builds.
    EXPECT_NO_THROW(render::Scene{buildBenchScene(s.bench, s.lighting, s.look)}) << a.panel;
  }
  EXPECT_EQ(files, 6);
  fs::remove(combined);
}

TEST(BenchScene, UnknownPanelsAndMissingTexturesFailAtTheirLine) {
  const fs::path dir = fs::temp_directory_path() / ("leosim-aug-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string base = "extends: " + std::string(LEOSIM_SOURCE_DIR) + "/configs/scenarios/default.yaml\n";
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  const auto unknown = write("unknown.yaml", base + "mockup:\n  augmentation: {panel: tinfoil}\n");
  try {
    loadScenario(unknown);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), unknown.string() +
                                         ":3:25: key 'mockup.augmentation.panel': expected one of none, printed_checker, white_paint, "
                                         "kapton_tape, fabric, gold_foil, noise, got tinfoil");
  }
  const auto alone = write("alone.yaml", "mockup:\n  augmentation: {panel: noise}\n");
  try {
    loadScenario(alone);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), alone.string() +
                                         ":2:25: key 'mockup.augmentation.panel': expected a panel described under "
                                         "mockup.augmentation.panels, and none is (an augmentation preset goes on top of a "
                                         "scenario: extends: [scenario.yaml, preset.yaml]), got noise");
  }
  const auto missing = write("missing.yaml", base + "mockup:\n  augmentation:\n    panels:\n      mine: {albedo_texture: nowhere.png}\n");
  try {
    loadScenario(missing);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              missing.string() + ":5:30: key 'mockup.augmentation.panels.mine.albedo_texture': expected an image file (" +
                  (dir / "nowhere.png").string() + " does not exist; `leosim assets` makes the shipped ones), got nowhere.png");
  }
  fs::remove_all(dir);
}

TEST(BenchScene, WithoutTheRobotTheSceneHasNoLinksAndIsPosedWithoutThem) {
  // robot: {render: false} (documented) once failed to pose: the poses named links the scene lacked.
  const fs::path dir = fs::temp_directory_path() / ("leosim-norobot-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "extends: " << LEOSIM_SOURCE_DIR << "/configs/scenarios/default.yaml\nrobot: {render: false}\n";
  const Scenario s = loadScenario(dir / "s.yaml");
  fs::remove_all(dir);
  const render::Scene scene(buildBenchScene(s.bench, s.lighting, s.look));
  for (const auto& g : scene.groups()) EXPECT_EQ(g.rfind("ur5e_link", 0), std::string::npos) << g;
  const auto poses = s.groupPosesAt(0.5);
  EXPECT_EQ(poses.size(), 1u);
  EXPECT_NO_THROW(scene.at(poses));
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

// The ring in the rendered object ids against the analytic image of the annulus between the port's
// inner and outer radii (the ground truth's parameters), at the fly-around's 0.6 m.
void expectRingMatchesTruth(const Scenario& s) {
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

TEST(BenchScene, RingMeshProjectsOntoTheGroundTruthAnnulus) {
  // The procedural port, and the one inside the generated .glb.
  const Scenario s = loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "configs/scenarios/fly_around.yaml");
  expectRingMatchesTruth(s);
  Scenario with_asset = s;
  with_asset.look = loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "configs/scenarios/crinkled_mylar.yaml").look;
  ASSERT_TRUE(with_asset.look.model);
  expectRingMatchesTruth(with_asset);
}

}  // namespace
}  // namespace leo::sim
