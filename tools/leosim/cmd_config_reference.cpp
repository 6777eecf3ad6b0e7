#include <fmt/format.h>

#include <fstream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "leo/core/atomic_file.h"
#include "leo/core/error.h"
#include "leo/sim/config/config_reference.h"

namespace leo::cli {

void addConfigReferenceCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("config-reference", "Regenerate the key tables of configs/README.md from the options structs");
  auto file = std::make_shared<std::string>("configs/README.md");
  auto write = std::make_shared<bool>(false);
  cmd->add_option("FILE", *file, "the config reference with <!-- keys: SECTION --> blocks");
  cmd->add_flag("--write", *write, "Rewrite FILE in place instead of printing it");
  cmd->callback([&action, file, write] {
    action = [file, write] {
      std::ifstream in(*file, std::ios::binary);
      if (!in) throw InputError(*file + ": cannot read the config reference");
      std::ostringstream text;
      text << in.rdbuf();
      const std::string updated = sim::withConfigReferenceTables(text.str(), *file);
      if (!*write) {
        fmt::print("{}", updated);
        return 0;
      }
      if (updated != text.str()) writeFileAtomically(*file, updated);
      fmt::print("{}: {}\n", *file, updated != text.str() ? "key tables regenerated" : "key tables already current");
      return 0;
    };
  });
}

}  // namespace leo::cli
