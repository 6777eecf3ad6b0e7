#include <fmt/format.h>

#include <memory>

#include "commands.h"
#include "leo/core/output_folder.h"
#include "leo/core/error.h"
#include "leo/detect/ring_filter.h"
#include "leo/sim/benchmarks/detection_benchmark.h"

namespace leo::cli {
namespace {

void addDetectionBenchmarkCommand(CLI::App& benchmark, Action& action) {
  auto* cmd = benchmark.add_subcommand(
      "detection",
      "Run the held-out detection benchmark: every suite scenario's events once, then the model's detections scored "
      "against ground truth; benchmark.csv and benchmark.md, per scenario and pooled");
  struct Args {
    std::string suite = "configs/benchmarks/detection/suite.yaml", out, model, shard = "0/1";
    sim::EvaluationOptions scoring;
    int threads = 0;
    bool reuse_runs = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("SUITE", a->suite, "Benchmark suite YAML");
  cmd->add_option("-o,--out", a->out, "Benchmark folder (runs/, scores/, benchmark.csv, benchmark.md)")->required();
  cmd->add_option("--model", a->model, "Ring-filter model to score (default: the suite's benchmark.model)");
  cmd->add_option("--min-ellipse-iou", a->scoring.min_ellipse_iou,
                  "A detection is the ring when its ellipse overlaps the true one by this IoU");
  cmd->add_option("--shard", a->shard, "i/n: run only scenarios k with k mod n = i (shards into one folder equal one run)");
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)");
  cmd->add_flag("--reuse-runs", a->reuse_runs,
                "Score the runs in DIR/runs that another leosim build made of the same scenarios and settings");
  cmd->callback([&action, a] {
    action = [a] {
      if (a->threads < 0) throw InputError("--threads: expected an integer >= 0, got " + std::to_string(a->threads));
      a->scoring.check();
      const sim::Shard shard = sim::parseShard(a->shard);
      const sim::DetectionBenchmarkSuite suite = sim::loadDetectionBenchmarkSuite(a->suite);
      sim::DetectionBenchmarkOptions o;
      o.model = a->model;
      o.scoring = a->scoring;
      o.threads = a->threads;
      o.shard = shard;
      o.reuse_runs = a->reuse_runs;
      if (!o.model.empty())
        detect::RingFilter::load(o.model);
      else if (suite.model)
        detect::RingFilter::load(*suite.model);
      prepareOutputFolder(a->out);
      const sim::DetectionBenchmarkResult r = sim::runDetectionBenchmark(suite, a->out, o);
      fmt::print("{}: shard {}/{} ran {} scenario(s); {} of {} scored{}; wrote {}/benchmark.csv and benchmark.md\n", suite.name,
                 shard.index, shard.count, r.scenarios_run, r.scores.size(), suite.scenarios.size(),
                 r.missing.empty() ? "" : fmt::format(" (still missing: {})", fmt::join(r.missing, ", ")), a->out);
      return 0;
    };
  });
}

}  // namespace

void addBenchmarkCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("benchmark", "Benchmarks of the pipeline against ground truth on held-out scenarios");
  cmd->require_subcommand(1);
  addDetectionBenchmarkCommand(*cmd, action);
}

}  // namespace leo::cli
