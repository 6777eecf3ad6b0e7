#include <fmt/format.h>

#include <array>
#include <cstdio>
#include <memory>

#include "commands.h"
#include "leo/core/error.h"
#include "leo/sim/jobs/slurm_job.h"

namespace leo::cli {
namespace {
namespace fs = std::filesystem;

bool onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::string p = path;
  for (size_t start = 0; start <= p.size();) {
    const size_t end = std::min(p.find(':', start), p.size());
    const fs::path candidate = fs::path(p.substr(start, end - start)) / program;
    std::error_code ec;
    if (end > start && fs::is_regular_file(candidate, ec)) return true;
    start = end + 1;
  }
  return false;
}

// Runs submit.sh and relays what it prints (the job ids).
int submit(const sim::SlurmJobFiles& files) {
  if (!onPath("sbatch"))
    throw InputError(fmt::format("--submit: sbatch is not on PATH; the scripts are written, submit them where Slurm runs with {}",
                                 files.submit_script.string()));
  const std::string command = "sh " + sim::shellQuote(files.submit_script.string()) + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) throw std::runtime_error("cannot run " + files.submit_script.string());
  std::string output;
  std::array<char, 512> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe.get())) output += buffer.data();
  const int rc = pclose(pipe.release());
  if (rc != 0)
    throw InputError(fmt::format("{}: sbatch refused the job: {}", files.submit_script.string(), output.empty() ? "no message" : output));
  fmt::print("{}", output);
  return 0;
}

void addJobCommand(CLI::App& slurm, Action& action, sim::SlurmJobKind kind, const std::string& what, const std::string& config_help) {
  auto* cmd = slurm.add_subcommand(sim::slurmJobKindName(kind),
                                   "Write (and with --submit, submit) " + what + " as a Slurm job array and its finish job");
  auto spec = std::make_shared<sim::SlurmJobSpec>();
  spec->kind = kind;
  auto do_submit = std::make_shared<bool>(false);
  auto leosim = std::make_shared<std::string>();
  auto config = std::make_shared<std::string>(), out = std::make_shared<std::string>();
  cmd->add_option("CONFIG", *config, config_help)->required();
  cmd->add_option("-o,--out", *out, "The job's folder (its output; the scripts, logs and state go in OUT/slurm/)")->required();
  cmd->add_option("--shards", spec->shards, "Array tasks, one shard each");
  cmd->add_option("--partition", spec->partition, "#SBATCH --partition");
  cmd->add_option("--time", spec->time_limit, "#SBATCH --time per task, e.g. 04:00:00");
  cmd->add_option("--cpus-per-task", spec->cpus_per_task, "#SBATCH --cpus-per-task, also each task's --threads");
  if (kind == sim::SlurmJobKind::kBenchmark) cmd->add_option("--model", spec->model, "Ring-filter model to score (default: the suite's)");
  cmd->add_option("--leosim", *leosim, "The leosim executable the tasks run (default: this one)");
  cmd->add_flag("--submit", *do_submit, "Submit with sbatch and print the job ids");
  cmd->callback([&action, spec, do_submit, leosim, config, out] {
    action = [spec, do_submit, leosim, config, out] {
      spec->config = *config;
      spec->out = *out;
      spec->leosim = leosim->empty() ? fs::read_symlink("/proc/self/exe") : fs::path(*leosim);
      const sim::SlurmJobFiles files = sim::writeSlurmJob(*spec);
      fmt::print("wrote {} ({} tasks) and {}\n", files.array_script.string(), spec->shards, files.finish_script.string());
      if (*do_submit) return submit(files);
      fmt::print("submit both with: {}\n(or sbatch {}, then sbatch --dependency=afterok:ARRAY_JOB_ID {})\n", files.submit_script.string(),
                 files.array_script.string(), files.finish_script.string());
      return 0;
    };
  });
}

const char* stateName(sim::ShardState s) {
  switch (s) {
    case sim::ShardState::kFinished: return "finished";
    case sim::ShardState::kStarted: return "started, not finished (running, or died: see its log)";
    case sim::ShardState::kNotStarted: return "not started";
  }
  return "?";
}

void addStatusCommand(CLI::App& slurm, Action& action) {
  auto* cmd = slurm.add_subcommand("status", "Which shards of a Slurm job finished, started or never started, from its folder alone");
  auto out = std::make_shared<std::string>();
  cmd->add_option("OUT", *out, "The job's folder (as given to leosim slurm ... --out)")->required();
  cmd->callback([&action, out] {
    action = [out] {
      const sim::SlurmJobStatus st = sim::readSlurmJobStatus(*out);
      int finished = 0;
      for (size_t i = 0; i < st.shards.size(); ++i) {
        finished += st.shards[i] == sim::ShardState::kFinished;
        const std::string note = st.started_note[i].empty() ? "" : " [" + st.started_note[i] + "]";
        fmt::print("shard {}/{}: {}{}\n", i, st.shards.size(), stateName(st.shards[i]), note);
      }
      fmt::print("finish job: {}\n", stateName(st.finish));
      fmt::print("{}: {} of {} shards finished{}\n", st.spec.out.string(), finished, st.shards.size(),
                 st.finish == sim::ShardState::kFinished ? ", finish job done" : "");
      const std::vector<int> again = st.toResubmit();
      const fs::path dir = st.spec.out / "slurm";
      if (!again.empty())
        fmt::print("once none is running, run the rest again: sbatch --array={} {}; then sbatch {}\n", fmt::join(again, ","),
                   (dir / "array.sbatch").string(), (dir / "finish.sbatch").string());
      else if (st.finish != sim::ShardState::kFinished)
        fmt::print("every shard finished; the finish job writes the result: sbatch {}\n", (dir / "finish.sbatch").string());
      return 0;
    };
  });
}

}  // namespace

void addSlurmCommand(CLI::App& app, Action& action) {
  auto* slurm = app.add_subcommand("slurm", "Run a dataset build, lighting study or detection benchmark on a Slurm cluster as a job array");
  slurm->require_subcommand(1);
  addJobCommand(*slurm, action, sim::SlurmJobKind::kDataset, "a dataset build", "Dataset YAML (configs/datasets/)");
  addJobCommand(*slurm, action, sim::SlurmJobKind::kStudy, "a lighting study", "Lighting study YAML (configs/studies/)");
  addJobCommand(*slurm, action, sim::SlurmJobKind::kBenchmark, "the detection benchmark",
                "Benchmark suite YAML (configs/benchmarks/detection/suite.yaml)");
  addStatusCommand(*slurm, action);
}

}  // namespace leo::cli
