#include <fmt/format.h>

#include <memory>

#include "commands.h"
#include "leo/core/error.h"
#include "leo/sim/mockup_asset.h"

namespace leo::cli {

void addAssetsCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("assets", "Generate the bench's glTF assets from a seed (the crinkled-Mylar mock-up); same seed, same bytes");
  struct Args {
    std::string out = "assets/mockup";
    sim::MylarMockupOptions mockup;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("-o,--out", a->out, "Folder for the .glb files (default assets/mockup)");
  cmd->add_option("--seed", a->mockup.seed, "Seed of the Mylar creases (default 7)");
  cmd->add_option("--cells", a->mockup.front_cells, "Facets per side of the front face (default 96)");
  cmd->add_option("--creases", a->mockup.creases, "Fold lines across the front face (default 40)");
  cmd->add_option("--crease-depth-m", a->mockup.crease_depth_m, "Largest fold height in m (default 0.0015)");
  cmd->callback([&action, a] {
    action = [a] {
      try {
        a->mockup.check();
      } catch (const OptionError& e) {
        throw InputError("--" + e.field() + ": expected " + e.expected() + ", got " + e.got());
      }
      const auto file = std::filesystem::path(a->out) / "mylar_bus.glb";
      const auto prims = sim::makeMylarMockup(a->mockup);
      render::writeGltfMeshes(file, prims);
      std::size_t triangles = 0;
      for (const auto& p : prims) triangles += p.mesh.triangles.size();
      fmt::print("wrote {} ({} primitives, {} triangles, seed {})\n", file.string(), prims.size(), triangles, a->mockup.seed);
      return 0;
    };
  });
}

}  // namespace leo::cli
