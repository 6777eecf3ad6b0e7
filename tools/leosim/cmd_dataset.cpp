#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <memory>

#include "commands.h"
#include "leo/core/output_folder.h"
#include "leo/core/error.h"
#include "leo/sim/datasets/dataset.h"

namespace leo::cli {

void addDatasetCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("dataset",
                                 "Make ring-filter training data (histogram + 3 px ring label per event window) with leosim's own chain");
  struct Args {
    std::string config, out, shard = "0/1";
    int threads = 0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("CONFIG", a->config, "Dataset YAML (configs/datasets/)")->required();
  cmd->add_option("-o,--out", a->out, "Dataset folder")->required();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)");
  cmd->add_option("--shard", a->shard, "i/n: build only sequences k with k mod n = i (shards into one folder equal one build)");
  cmd->callback([&action, a] {
    action = [a] {
      if (a->threads < 0) throw InputError("--threads: expected an integer >= 0, got " + std::to_string(a->threads));
      const sim::DatasetShard shard = sim::parseShard(a->shard);
      const sim::DatasetConfig c = sim::loadDatasetConfig(a->config);
      prepareOutputFolder(a->out);
      const sim::DatasetBuildResult r = sim::buildDataset(c, a->out, a->threads, shard);
      // A drawn set has 1,500 sequences: name the first few missing, count the rest.
      constexpr size_t kNamed = 5;
      const std::vector<std::string> named(r.missing.begin(),
                                           r.missing.begin() + static_cast<std::ptrdiff_t>(std::min(kNamed, r.missing.size())));
      const std::string more = r.missing.size() > kNamed ? fmt::format(" and {} more", r.missing.size() - kNamed) : "";
      fmt::print("{}: shard {}/{} built {} sequence(s); {}/samples.csv lists {} samples from {} of {} sequences{}\n", a->config,
                 shard.index, shard.count, r.sequences_built, a->out, r.samples, static_cast<size_t>(c.sequenceCount()) - r.missing.size(),
                 c.sequenceCount(), r.missing.empty() ? "" : fmt::format(" (still missing: {}{})", fmt::join(named, ", "), more));
      return 0;
    };
  });
}

}  // namespace leo::cli
