#include <fmt/format.h>

#include <memory>

#include "commands.h"
#include "leo/sim/datasets/dataset.h"
#include "leo/sim/run/run.h"
#include "leo/sim/config/scenario.h"

namespace leo::cli {

void addCheckCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("check", "Validate a scenario, bench or preset file (and everything it extends) without running it");
  auto file = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  cmd->add_option("CONFIG", *file, "YAML file")->required();
  cmd->add_flag("--force", *force, "Accept a run past the size bound, as leosim run --force does");
  cmd->callback([&action, file, force] {
    action = [file, force] {
      // A dataset file is told apart by its top-level `dataset:` section.
      if (sim::loadConfigFile(*file)->find("dataset")) {
        const sim::DatasetConfig d = sim::loadDatasetConfig(*file);
        fmt::print("{}: ok (dataset, {} sequences{})\n", *file, d.sequenceCount(),
                   d.random ? fmt::format(", {} of them drawn", d.random->count) : "");
        return 0;
      }
      const sim::Scenario s = sim::loadScenario(*file);
      // What `leosim run` checks before its first frame, checked here too.
      sim::RunOptions o = s.run;
      o.force = *force;
      sim::checkRunInputs(s, o);
      fmt::print("{}: ok (scenario '{}', trajectory {}, {:.3g} s)\n", *file, s.name, s.trajectory_kind, s.endTime() - s.startTime());
      return 0;
    };
  });
}

}  // namespace leo::cli
