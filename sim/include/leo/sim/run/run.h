#pragma once
// `leosim run`: trajectory → photometric frames (fixed rate or ESIM-style adaptive) → sensor chain
// (lens, DVS events, APS frames) with the ring ground truth at every render time, checkpointed by
// segment so a killed run resumes bit-exactly; then detection scored against the truth. Everything
// goes into one run folder. The steps are in sim/src/run/run_simulate.cpp and run_finish.cpp.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "leo/detect/ring_filter.h"
#include "leo/sim/run/run_options.h"
#include "leo/sim/config/scenario.h"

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
