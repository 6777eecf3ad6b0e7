#include <fmt/format.h>

#include <memory>

#include "commands.h"
#include "leo/core/output_folder.h"
#include "leo/core/error.h"
#include "leo/sim/bench/augmentation_textures.h"
#include "leo/sim/bench/mockup_asset.h"
#include "leo/sim/config/scenario.h"

namespace leo::cli {

void addAssetsCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("assets",
                                 "Generate the bench's assets from a seed: the crinkled-Mylar mock-up with its docking port (glTF) and the "
                                 "augmentation panels' textures (PNG); same seed, same bytes");
  struct Args {
    std::string out = "assets", scene = "scenes/leo_bench.yaml";
    sim::MylarMockupOptions mockup;
    std::uint64_t texture_seed = 11;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("-o,--out", a->out, "Assets folder: writes mockup/mylar_bus.glb and textures/*.png");
  cmd->add_option("--scene", a->scene, "Bench scene whose mockup.port and mockup_from_ring the port is built from");
  cmd->add_option("--texture-seed", a->texture_seed, "Seed of the augmentation textures");
  cmd->add_option("--seed", a->mockup.seed, "Seed of the Mylar creases");
  cmd->add_option("--cells", a->mockup.front_cells, "Facets per side of the front face");
  cmd->add_option("--creases", a->mockup.creases, "Fold lines across the front face");
  cmd->add_option("--crease-depth-m", a->mockup.crease_depth_m, "Largest fold height in m");
  cmd->callback([&action, a] {
    action = [a] {
      try {
        a->mockup.check();
      } catch (const OptionError& e) {
        throw flagError(e, {{"front_cells", "cells"}});
      }
      const sim::Scenario bench = sim::loadScenario(a->scene);
      a->mockup.port = bench.bench.port;
      a->mockup.mockup_from_ring = bench.bench.mockup_from_ring;
      prepareOutputFolder(a->out);
      const auto file = std::filesystem::path(a->out) / "mockup" / "mylar_bus.glb";
      const auto prims = sim::makeMylarMockup(a->mockup);
      render::writeGltfMeshes(file, prims);
      std::size_t triangles = 0;
      for (const auto& p : prims) triangles += p.mesh.triangles.size();
      fmt::print("wrote {} ({} primitives, {} triangles, seed {})\n", file.string(), prims.size(), triangles, a->mockup.seed);
      const auto textures = sim::makeAugmentationTextures(a->texture_seed);
      for (const auto& t : textures) sim::writeTexturePng(std::filesystem::path(a->out) / "textures" / (t.name + ".png"), t);
      fmt::print("wrote {} textures to {} (seed {})\n", textures.size(), (std::filesystem::path(a->out) / "textures").string(),
                 a->texture_seed);
      return 0;
    };
  });
}

}  // namespace leo::cli
