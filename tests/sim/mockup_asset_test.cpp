#include "leo/sim/mockup_asset.h"

#include <gtest/gtest.h>

#include "leo/core/error.h"
#include "leo/sim/scenario.h"
#include "temp_dir.h"

namespace leo::sim {
namespace {
namespace fs = std::filesystem;
using leo::testing::TempDir;

TEST(MockupAsset, SameSeedSameBytesAndTheCommittedAssetIsWhatTheGeneratorMakes) {
  TempDir dir;
  MylarMockupOptions o;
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
    EXPECT_EQ(std::string(e.what()).rfind(missing.string() + ":4:12: key 'mockup.look.model': expected a readable glTF 2.0 mock-up (", 0), 0u) << e.what();
  }
  const std::string asset = std::string(LEOSIM_SOURCE_DIR) + "/assets/mockup/mylar_bus.glb";
  const auto unmapped = dir.write("unmapped.yaml", base + "mockup:\n  look:\n    model: " + asset + "\n    materials: {mylar: mylar}\n");
  try {
    loadScenario(unmapped);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), unmapped.string() + ":5:16: key 'mockup.look.materials': expected a bench material for the glTF material 'aluminium' of " +
                                         asset + " (one of black_wall, port_body, mylar, retroreflective_tape, aluminium, white_paint), got a map");
  }
  const auto wrong = dir.write("wrong.yaml", base + "mockup:\n  look:\n    model: " + asset + "\n    materials: {mylar: gold_leaf, aluminium: aluminium}\n");
  EXPECT_THROW(loadScenario(wrong), InputError);
  const Scenario ok = loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "configs/scenarios/crinkled_mylar.yaml");
  ASSERT_TRUE(ok.look.model);
  EXPECT_EQ(ok.look.model->size(), 4u);
}

}  // namespace
}  // namespace leo::sim
