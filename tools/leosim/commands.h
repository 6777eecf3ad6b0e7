#pragma once
// Each subcommand registers itself on the app and leaves the work to run after parsing in `action`,
// so main() is the one place that turns exceptions into exit codes (0 ok, 2 bad input, 1 internal;
// 3 when --expect thresholds are not met).
#include <CLI/CLI.hpp>
#include <functional>
#include <initializer_list>
#include <utility>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "leo/core/error.h"
#include "leo/sim/run/expectations.h"

namespace leo::cli {

using Action = std::function<int()>;

void addAssetsCommand(CLI::App& app, Action& action);
void addCheckCommand(CLI::App& app, Action& action);
void addTruthCommand(CLI::App& app, Action& action);
void addRenderCommand(CLI::App& app, Action& action);
void addRunCommand(CLI::App& app, Action& action);
void addDatasetCommand(CLI::App& app, Action& action);
void addTrainCommand(CLI::App& app, Action& action);
void addDetectCommand(CLI::App& app, Action& action);
void addEvalCommand(CLI::App& app, Action& action);
void addEventsCommand(CLI::App& app, Action& action);
void addStudyCommand(CLI::App& app, Action& action);
void addBenchmarkCommand(CLI::App& app, Action& action);
void addSlurmCommand(CLI::App& app, Action& action);
void addConfigReferenceCommand(CLI::App& app, Action& action);
void addReportCommand(CLI::App& app, Action& action);
void addCharacteriseCommand(CLI::App& app, Action& action);

// The command-line flag that sets an option struct's field: "--" and the field with dashes, or the
// flag renames gives it (a field named unlike its flag).
inline std::string flagForField(std::string field, std::initializer_list<std::pair<const char*, const char*>> renames = {}) {
  for (const auto& [from, to] : renames)
    if (field == from) field = to;
  for (char& c : field)
    if (c == '_') c = '-';
  return "--" + field;
}

// An option struct's complaint, said in terms of the flag that set it.
inline InputError flagError(const OptionError& e, std::initializer_list<std::pair<const char*, const char*>> renames = {}) {
  return InputError(flagForField(e.field(), renames) + ": expected " + e.expected() + ", got " + e.got());
}

// Prints one PASS/FAIL line per threshold read from expect_file; returns 0, or 3 when any failed.
int reportExpectations(const nlohmann::json& summary, const std::vector<sim::Expectation>& expectations, const std::string& expect_file);

}  // namespace leo::cli
