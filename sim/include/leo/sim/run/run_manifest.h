#pragma once
// manifest.json of a run folder: what was run (the config as resolved, after `extends`), with which
// seed, by which build (version, git hash, dependency versions), and when it started and ended.
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "leo/sim/config/config_node.h"

namespace leo::sim {

// The merged document as JSON: numbers and booleans typed, other scalars as strings.
nlohmann::json configToJson(const ConfigNode& node);

class RunManifest {
 public:
  RunManifest(std::string command, const std::filesystem::path& config_file, const ConfigNode* resolved, std::uint64_t seed);
  void set(const std::string& key, nlohmann::json value) { doc_[key] = std::move(value); }
  // Writes atomically; call again at the end with finished = true.
  void write(const std::filesystem::path& run_dir, bool finished);
  const nlohmann::json& json() const { return doc_; }

 private:
  nlohmann::json doc_;
};

std::string isoTimestampUtc(std::chrono::system_clock::time_point t);

struct Scenario;
// Every option of the scenario's sections that declare theirs (leo/core/option_archive.h), with the
// value the run used, defaults included: the manifest's "options".
nlohmann::json scenarioOptionsJson(const Scenario& s);

}  // namespace leo::sim
