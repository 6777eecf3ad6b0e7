#pragma once
// `leosim benchmark detection`: the held-out detection benchmark. A suite (configs/benchmarks/
// detection/suite.yaml) lists scenarios no training data may touch. Each is run once without a model
// (DIR/runs/NAME: events and ground truth, resumable like any run), then the model's pipeline runs on
// the run's event file and is scored against its labels (DIR/scores/NAME.json, keyed by the model's
// SHA-1, the match rule, the run and the build that scored it, so a new model or detector re-scores
// in seconds on the same events). The report
// (benchmark.csv, benchmark.md) pools every scored scenario present, whichever shard scored it.
// A scenario marked `hard_case: true` (a case the real bench fails on, such as a target barely
// moving) is reported on its own, not pooled, with its APS frames' saturation over the ring.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "leo/sim/run/saturation_csv.h"
#include "leo/sim/truth/evaluation.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/jobs/shard.h"

namespace leo::sim {

struct BenchmarkScenario {
  std::string name;
  std::shared_ptr<const Scenario> scenario;  // loaded (and so checked) with the suite
  RunOptions run;                            // the scenario's run settings, overridden where the suite says
  bool hard_case = false;                    // reported apart, not pooled; run with its APS frames
};

struct DetectionBenchmarkSuite {
  std::filesystem::path source_file;
  std::string name;
  std::optional<std::filesystem::path> model;  // the suite's default model
  std::vector<BenchmarkScenario> scenarios;
};

// Throws ConfigError (file:line:column: key ...) on any bad input.
DetectionBenchmarkSuite loadDetectionBenchmarkSuite(const std::filesystem::path& file);

// The benchmark scenario whose trajectory `s` follows (the same joint angles over both time spans,
// to 1e-9 rad), or nullptr. A scenario without a trajectory matches none.
const BenchmarkScenario* heldOutScenarioAlike(const Scenario& s, const DetectionBenchmarkSuite& suite);

struct DetectionBenchmarkOptions {
  std::filesystem::path model;  // empty: the suite's
  EvaluationOptions scoring;
  int threads = 0;
  Shard shard;
  // Score runs another leosim build made of the same scenario and settings instead of running them
  // again (a new model or detector on the same events).
  bool reuse_runs = false;
};

struct BenchmarkScenarioScore {
  std::string name;
  bool port_present = true;
  bool hard_case = false;
  Evaluation evaluation;
  std::optional<SaturationSummary> aps_ring_saturation;  // hard cases: the APS frames over the ring (empty: no frame saw it)
  double detect_s = 0.0;                                 // wall time of the pipeline over the scenario's windows (a timing field)
};

struct DetectionBenchmarkResult {
  int scenarios_run = 0;                       // rendered or scored by this call
  std::vector<BenchmarkScenarioScore> scores;  // every scenario scored with this model, in suite order
  std::vector<std::string> missing;            // scenarios no shard has scored with this model yet
};

// Runs and scores this shard's scenarios (skipping what is already done), then rewrites
// DIR/benchmark.csv and DIR/benchmark.md from every score present for this model.
DetectionBenchmarkResult runDetectionBenchmark(const DetectionBenchmarkSuite& suite, const std::filesystem::path& out_dir,
                                               const DetectionBenchmarkOptions& options);

// The report's two files. Columns named *_s or latency_* are timings: the only fields that differ
// between two builds of the same benchmark.
void writeBenchmarkReport(const std::filesystem::path& out_dir, const std::string& suite_name, const std::string& model_label,
                          const std::vector<BenchmarkScenarioScore>& scores, const std::vector<std::string>& missing);

}  // namespace leo::sim
