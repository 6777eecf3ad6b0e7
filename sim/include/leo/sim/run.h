#pragma once
// `leosim run`: trajectory → photometric frames → lens → DVS events, with the ring ground truth at
// every render time. Frames are rendered at a fixed rate for now (the ESIM-style adaptive sampler
// and detection join in later stages); everything is written into one run folder.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "leo/detect/ring_filter.h"
#include "leo/sim/run_options.h"
#include "leo/sim/scenario.h"

namespace leo::sim {

struct RunSummary {
  nlohmann::json json;  // the summary.json document
};

// What makes two runs the same run (the resolved config, seed, variant, run options and build): a
// folder holding a finished run of this identity is not redone, and its checkpoints resume only it.
nlohmann::json runIdentity(const Scenario& scenario, const RunOptions& options);
// The identity the finished run in `dir` was made with (summary written, no checkpoint left), or
// null when it holds none.
nlohmann::json finishedRunKey(const std::filesystem::path& dir);
// The summary.json of the finished run of this identity in `dir`, if there is one: how sharded jobs
// see what other shards finished.
std::optional<nlohmann::json> finishedRunSummary(const std::filesystem::path& dir, const nlohmann::json& identity);

// What a run reads besides its config, checked before its first frame (and by `leosim check`): its
// size against the bound (run_size.h), every panel texture, and the model, loaded (nullopt without
// one). Throws InputError.
std::optional<detect::RingFilter> checkRunInputs(const Scenario& scenario, const RunOptions& options);

RunSummary runScenario(const Scenario& scenario, const RunOptions& options, const std::filesystem::path& out_dir);

}  // namespace leo::sim
