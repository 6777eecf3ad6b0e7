#include "leo/sim/bench/mockup_asset.h"

#include "leo/sim/bench/augmentation_textures.h"
#include "leo/sim/bench/docking_port_mesh.h"
#include "leo/render/textures/texture_library.h"

#include <gtest/gtest.h>

#include "leo/core/error.h"
#include "leo/sim/config/scenario.h"
#include "temp_dir.h"

namespace leo::sim {
namespace {
namespace fs = std::filesystem;
using leo::testing::TempDir;

// The generator's options as `leosim assets` sets them: the port from the bench scene.
MylarMockupOptions benchMockupOptions() {
  const Scenario bench = loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "scenes/leo_bench.yaml");
  MylarMockupOptions o;
  o.port = bench.bench.port;
  o.mockup_from_ring = bench.bench.mockup_from_ring;
  return o;
}

TEST(MockupAsset, SameSeedSameBytesAndTheCommittedAssetIsWhatTheGeneratorMakes) {
  TempDir dir;
  MylarMockupOptions o = benchMockupOptions();
  render::writeGltfMeshes(dir.path() / "a.glb", makeMylarMockup(o));
  render::writeGltfMeshes(dir.path() / "b.glb", makeMylarMockup(o));
  const std::string a = leo::testing::readFile(dir.path() / "a.glb");
  EXPECT_TRUE(a == leo::testing::readFile(dir.path() / "b.glb"));
  EXPECT_TRUE(a == leo::testing::readFile(fs::path(LEOSIM_SOURCE_DIR) / "assets/mockup/mylar_bus.glb"))
      << "assets/mockup/mylar_bus.glb is stale: regenerate it with `leosim assets`";
  o.seed = 8;
  render::writeGltfMeshes(dir.path() / "c.glb", makeMylarMockup(o));
  EXPECT_FALSE(a == leo::testing::readFile(dir.path() / "c.glb"));
}

TEST(MockupAsset, CarriesThePortTheBenchDescribesAndUvsOverTheFace) {
  const MylarMockupOptions o = benchMockupOptions();
  const auto prims = makeMylarMockup(o);
  std::vector<std::string> nodes;
  for (const auto& p : prims) nodes.push_back(p.node);
  EXPECT_EQ(nodes, (std::vector<std::string>{"bus_front", "bus_sides", "bus_back", "bracket", "port_body", "ring", "marker_0", "marker_1",
                                             "marker_2"}));
  const auto port = makeDockingPortPrimitives(o.port, o.mockup_from_ring);
  for (size_t k = 0; k < port.size(); ++k) EXPECT_EQ(prims[4 + k].mesh.positions, port[k].mesh.positions) << port[k].node;
  // The front face's uvs span [0, 1]² with v = 0 at the top edge (+y).
  const auto& front = prims[0].mesh;
  ASSERT_EQ(front.uvs.size(), front.positions.size());
  for (size_t i = 0; i < front.uvs.size(); ++i) {
    EXPECT_NEAR(front.uvs[i].x(), front.positions[i].x() / 0.5f + 0.5f, 1e-5f);
    EXPECT_NEAR(front.uvs[i].y(), 0.5f - front.positions[i].y() / 0.5f, 1e-5f);
  }
}

TEST(MockupAsset, AugmentationTexturesAreSeededAndTheCommittedOnesAreWhatTheGeneratorMakes) {
  TempDir dir;
  const auto a = makeAugmentationTextures(11), b = makeAugmentationTextures(11), c = makeAugmentationTextures(12);
  std::vector<std::string> names;
  for (const auto& t : a) names.push_back(t.name);
  EXPECT_EQ(names, (std::vector<std::string>{"printed_checker", "white_paint", "kapton_tape", "fabric", "fabric_normal", "gold_foil_normal",
                                             "noise"}));
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].values, b[k].values) << a[k].name;
    for (float v : a[k].values) ASSERT_TRUE(v >= 0.0f && v <= 1.0f) << a[k].name;
    writeTexturePng(dir.path() / (a[k].name + ".png"), a[k]);
    EXPECT_TRUE(leo::testing::readFile(dir.path() / (a[k].name + ".png")) ==
                leo::testing::readFile(fs::path(LEOSIM_SOURCE_DIR) / "assets/textures" / (a[k].name + ".png")))
        << "assets/textures/" << a[k].name << ".png is stale: regenerate it with `leosim assets`";
  }
  // Written and read back through the renderer's texture library: the same linear values at texel
  // centres, to the 8-bit quantisation (in sRGB for albedo, linear for normal maps).
  render::TextureLibrary library;
  for (const size_t k : {size_t{1}, size_t{5}}) {
    const auto& t = a[k];
    const int id = library.add((dir.path() / (t.name + ".png")).string(), t.srgb);
    for (int y = 0; y < t.height; y += 37)
      for (int x = 0; x < t.width; x += 41) {
        const Eigen::Vector3d v = library.lookup(id, {(x + 0.5) / t.width, (y + 0.5) / t.height});
        for (int ch = 0; ch < 3; ++ch) {
          const double expected = t.values[static_cast<size_t>(3 * (y * t.width + x) + ch)];
          EXPECT_NEAR(v[ch], expected, t.srgb ? 0.004 : 0.5 / 255 + 1e-6) << t.name << " " << x << "," << y;
        }
      }
  }
  // Seeded images change with the seed; the checkerboard has no randomness.
  EXPECT_EQ(a[0].values, c[0].values);
  EXPECT_NE(a[1].values, c[1].values);
  // Normal maps are unit normals around +z: their blue channel stays above the middle.
  for (size_t i = 2; i < a[5].values.size(); i += 3) ASSERT_GT(a[5].values[i], 0.5f);
}

TEST(MockupAsset, FoldsStayShallowAndTheFaceStaysFlatUnderThePort) {
  MylarMockupOptions o;
  const auto prims = makeMylarMockup(o);
  ASSERT_EQ(prims[0].node, "bus_front");
  float z_min = 0, z_max = 0;
  for (const auto& p : prims[0].mesh.positions) {
    z_min = std::min(z_min, p.z()), z_max = std::max(z_max, p.z());
    if (static_cast<double>(p.head<2>().norm()) < o.port_clearance_m) {
      EXPECT_EQ(p.z(), 0.0f);
    }
  }
  // Clamped at two fold heights (as float).
  EXPECT_LE(z_max, 2.0f * static_cast<float>(o.crease_depth_m));
  EXPECT_GE(z_min, -2.0f * static_cast<float>(o.crease_depth_m));
  EXPECT_GT(static_cast<double>(z_max - z_min), 0.5 * o.crease_depth_m);  // there are folds
  o.front_cells = 1;
  EXPECT_THROW(makeMylarMockup(o), OptionError);
}

TEST(MockupAsset, ScenesNamingAMissingAssetOrAnUnmappedMaterialFailAtTheirLine) {
  TempDir dir;
  const std::string base = "extends: " + std::string(LEOSIM_SOURCE_DIR) + "/configs/scenarios/default.yaml\n";
  const auto missing = dir.write("missing.yaml", base + "mockup:\n  look:\n    model: nowhere.glb\n");
  try {
    loadScenario(missing);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(missing.string() + ":4:12: key 'mockup.look.model': expected a readable glTF 2.0 mock-up (", 0),
              0u)
        << e.what();
  }
  const std::string asset = std::string(LEOSIM_SOURCE_DIR) + "/assets/mockup/mylar_bus.glb";
  const auto unmapped = dir.write("unmapped.yaml", base + "mockup:\n  look:\n    model: " + asset + "\n    materials: {mylar: mylar}\n");
  try {
    loadScenario(unmapped);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              unmapped.string() + ":5:16: key 'mockup.look.materials': expected a bench material for the glTF material 'aluminium' of " +
                  asset + " (one of black_wall, port_body, mylar, retroreflective_tape, aluminium, white_paint), got a map");
  }
  const auto wrong = dir.write(
      "wrong.yaml", base + "mockup:\n  look:\n    model: " + asset + "\n    materials: {mylar: gold_leaf, aluminium: aluminium}\n");
  EXPECT_THROW(loadScenario(wrong), InputError);
  const Scenario ok = loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "configs/scenarios/crinkled_mylar.yaml");
  ASSERT_TRUE(ok.look.model);
  EXPECT_EQ(ok.look.model->size(), 9u);
  // An asset whose ring is not the one the ground truth describes is refused at the model key.
  const auto other_ring =
      dir.write("other_ring.yaml", "extends: " + std::string(LEOSIM_SOURCE_DIR) + "/configs/scenarios/crinkled_mylar.yaml\n" +
                                       "mockup:\n  port:\n    ring_radius_m: 0.12\n");
  try {
    loadScenario(other_ring);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "key 'mockup.look.model': expected a ring node matching mockup.port and mockup_from_ring (radii 0.1140–0.1260 m "
                  "in z = 0), but " +
                  asset + " has radii 0.0940–0.1060 m"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace leo::sim
