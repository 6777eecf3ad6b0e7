#include <fmt/format.h>

#include <memory>

#include "commands.h"
#include "leo/core/error.h"
#include "leo/sim/dataset.h"

namespace leo::cli {

void addDatasetCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("dataset", "Make ring-filter training data (histogram + 3 px ring label per event window) with leosim's own chain");
  struct Args {
    std::string config, out;
    int threads = 0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("CONFIG", a->config, "Dataset YAML (configs/datasets/)")->required();
  cmd->add_option("-o,--out", a->out, "Dataset folder")->required();
  cmd->add_option("--threads", a->threads, "Worker threads (default: all cores)");
  cmd->callback([&action, a] {
    action = [a] {
      if (a->threads < 0) throw InputError("--threads: expected an integer >= 0, got " + std::to_string(a->threads));
      const sim::DatasetConfig c = sim::loadDatasetConfig(a->config);
      const int n = sim::buildDataset(c, a->out, a->threads);
      fmt::print("{}: {} samples from {} sequences; wrote {}/samples.csv\n", a->config, n, c.sequences.size(), a->out);
      return 0;
    };
  });
}

}  // namespace leo::cli
