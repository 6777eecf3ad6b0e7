#include "leo/sim/jobs/slurm_job.h"

#include <fmt/format.h>

#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "leo/core/atomic_file.h"
#include "leo/core/error.h"
#include "leo/sim/benchmarks/detection_benchmark.h"
#include "leo/sim/datasets/dataset.h"
#include "leo/sim/studies/lighting_study.h"

namespace leo::sim {
namespace fs = std::filesystem;
namespace {

// The leosim subcommand words and its config argument.
std::vector<std::string> commandWords(const SlurmJobSpec& s) {
  switch (s.kind) {
    case SlurmJobKind::kDataset: return {"dataset", s.config.string()};
    case SlurmJobKind::kStudy: return {"study", "lighting", s.config.string()};
    case SlurmJobKind::kBenchmark: return {"benchmark", "detection", s.config.string()};
  }
  return {};
}

std::string commandLine(const SlurmJobSpec& s, const std::string& shard_arg) {
  std::string line = shellQuote(s.leosim.string()) + " -q";
  for (const auto& w : commandWords(s)) line += " " + shellQuote(w);
  line += " --out " + shellQuote(s.out.string());
  if (s.kind == SlurmJobKind::kBenchmark && !s.model.empty()) line += " --model " + shellQuote(s.model);
  if (!shard_arg.empty()) line += " --shard " + shard_arg;
  return line + " --threads \"${SLURM_CPUS_PER_TASK:-0}\"";
}

std::string header(const SlurmJobSpec& s, const std::string& name, const std::string& log) {
  std::string h = "#!/bin/bash\n";
  h += fmt::format("#SBATCH --job-name={}\n#SBATCH --output={}\n#SBATCH --cpus-per-task={}\n", name, log, s.cpus_per_task);
  if (!s.partition.empty()) h += "#SBATCH --partition=" + s.partition + "\n";
  if (!s.time_limit.empty()) h += "#SBATCH --time=" + s.time_limit + "\n";
  return h;
}

// A task's body: its state marker `stem` (a shell word, expanded) is `.started` while the command
// runs and becomes `.done` only when it succeeded, which is all `status` reads.
std::string markedTask(const std::string& state_dir, const std::string& stem, const std::string& job_id, const std::string& command) {
  std::string b = "set -euo pipefail\nstate=" + state_dir + "\n";
  b += "rm -f \"$state/" + stem + ".done\"\n";
  b += "echo \"job " + job_id + " on $(hostname) at $(date -u +%Y-%m-%dT%H:%M:%SZ)\" > \"$state/" + stem + ".started\"\n";
  b += command + "\n";
  return b + "mv \"$state/" + stem + ".started\" \"$state/" + stem + ".done\"\n";
}

// Checks a value that goes into an #SBATCH line verbatim: no spaces, quotes or line breaks.
void checkSbatchWord(const std::string& option, const std::string& value) {
  for (char c : value)
    if (std::isspace(static_cast<unsigned char>(c)) || c == '\'' || c == '"' || c == '\\' || c == '#')
      throw InputError(fmt::format("{}: expected one word for #SBATCH (no spaces, quotes or #), got '{}'", option, value));
}

std::string readSmallFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

}  // namespace

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

SlurmJobKind parseSlurmJobKind(const std::string& t) {
  if (t == "dataset") return SlurmJobKind::kDataset;
  if (t == "study") return SlurmJobKind::kStudy;
  if (t == "benchmark") return SlurmJobKind::kBenchmark;
  throw InputError("job kind: expected dataset, study or benchmark, got '" + t + "'");
}

const char* slurmJobKindName(SlurmJobKind k) {
  switch (k) {
    case SlurmJobKind::kDataset: return "dataset";
    case SlurmJobKind::kStudy: return "study";
    case SlurmJobKind::kBenchmark: return "benchmark";
  }
  return "?";
}

void SlurmJobSpec::check() const {
  if (shards < 1 || shards > 100000) throw InputError(fmt::format("--shards: expected an integer in 1..100000, got {}", shards));
  if (cpus_per_task < 1 || cpus_per_task > 4096)
    throw InputError(fmt::format("--cpus-per-task: expected an integer in 1..4096, got {}", cpus_per_task));
  checkSbatchWord("--partition", partition);
  checkSbatchWord("--time", time_limit);
  if (out.empty()) throw InputError("--out: expected a folder, got an empty path");
  if (fs::exists(out) && !fs::is_directory(out)) throw InputError(out.string() + ": --out names a file, expected a folder");
  if (!fs::is_regular_file(leosim))
    throw InputError("--leosim: expected the leosim executable, got '" + leosim.string() + "' (not a file)");
}

SlurmJobFiles writeSlurmJob(const SlurmJobSpec& spec_in) {
  SlurmJobSpec s = spec_in;
  s.check();
  s.config = fs::absolute(s.config).lexically_normal();
  s.out = fs::absolute(s.out).lexically_normal();
  s.leosim = fs::absolute(s.leosim).lexically_normal();
  if (!s.model.empty()) s.model = fs::absolute(s.model).lexically_normal().string();
  // Read the config as the tasks will, so a bad one fails here and not on the cluster.
  switch (s.kind) {
    case SlurmJobKind::kDataset: (void)loadDatasetConfig(s.config); break;
    case SlurmJobKind::kStudy: (void)loadLightingStudy(s.config); break;
    case SlurmJobKind::kBenchmark: (void)loadDetectionBenchmarkSuite(s.config); break;
  }
  SlurmJobFiles f;
  f.dir = s.out / "slurm";
  std::error_code ec;
  for (const fs::path& d : {f.dir / "logs", f.dir / "state"}) {
    fs::create_directories(d, ec);
    if (ec) throw InputError(fmt::format("{}: cannot create the folder ({})", d.string(), ec.message()));
  }
  const std::string kind = slurmJobKindName(s.kind);
  const std::string state = shellQuote((f.dir / "state").string());
  const std::string name = "leosim-" + kind + "-" + s.out.filename().string();

  f.array_script = f.dir / "array.sbatch";
  std::string array = header(s, name, (f.dir / "logs" / "shard-%a.out").string());
  array += fmt::format("#SBATCH --array=0-{}\n", s.shards - 1);
  array += "# One shard per array task. A task that died is run again with: sbatch --array=I " + f.array_script.string() + "\n";
  array += "shard=${SLURM_ARRAY_TASK_ID:?submit this script with sbatch: it is a job array}\n";
  array += markedTask(state, "shard-$shard", "${SLURM_ARRAY_JOB_ID:-local}_$shard", commandLine(s, fmt::format("\"$shard/{}\"", s.shards)));
  writeFileAtomically(f.array_script, array);

  f.finish_script = f.dir / "finish.sbatch";
  std::string finish = header(s, name + "-finish", (f.dir / "logs" / "finish.out").string());
  finish += "# After every shard: the same command without a shard finds all items done and writes the index or table.\n";
  finish += markedTask(state, "finish", "${SLURM_JOB_ID:-local}", commandLine(s, ""));
  writeFileAtomically(f.finish_script, finish);

  f.submit_script = f.dir / "submit.sh";
  std::string submit = "#!/bin/sh\n# Submits the array, then the finish job to run once every array task has succeeded.\nset -e\n";
  submit += "array=$(sbatch --parsable " + shellQuote(f.array_script.string()) + ")\narray=${array%%;*}\n";
  submit += "finish=$(sbatch --parsable --dependency=afterok:$array --kill-on-invalid-dep=yes " + shellQuote(f.finish_script.string()) +
            ")\nfinish=${finish%%;*}\n";
  submit += "echo \"array job $array (" + std::to_string(s.shards) + " tasks), finish job $finish\"\n";
  writeFileAtomically(f.submit_script, submit);
  fs::permissions(f.submit_script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add, ec);

  const nlohmann::json job = {
      {"kind", kind},       {"config", s.config.string()},      {"out", s.out.string()},    {"leosim", s.leosim.string()},
      {"shards", s.shards}, {"cpus_per_task", s.cpus_per_task}, {"partition", s.partition}, {"time", s.time_limit},
      {"model", s.model}};
  // A job of other settings written over an old one: the old tasks' state says nothing about the new.
  std::ifstream old_job(f.dir / "job.json");
  if (old_job) {
    const auto old = nlohmann::json::parse(old_job, nullptr, false);
    if (old != job) {
      std::vector<fs::path> stale;
      for (const auto& e : fs::directory_iterator(f.dir / "state")) stale.push_back(e.path());
      for (const auto& p : stale) fs::remove(p, ec);
    }
  }
  writeFileAtomically(f.dir / "job.json", job.dump(2) + "\n");
  return f;
}

std::vector<int> SlurmJobStatus::toResubmit() const {
  std::vector<int> r;
  for (size_t i = 0; i < shards.size(); ++i)
    if (shards[i] != ShardState::kFinished) r.push_back(static_cast<int>(i));
  return r;
}

SlurmJobStatus readSlurmJobStatus(const fs::path& out) {
  const fs::path dir = out / "slurm", job_file = dir / "job.json";
  std::ifstream in(job_file);
  if (!in) throw InputError(job_file.string() + ": no Slurm job here (expected the job.json `leosim slurm` writes)");
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("shards") || !j["shards"].is_number_integer() || !j.contains("kind"))
    throw InputError(job_file.string() + ": expected the job.json `leosim slurm` writes (kind, shards, ...), got something else");
  SlurmJobStatus st;
  try {
    st.spec.kind = parseSlurmJobKind(j["kind"].is_string() ? j["kind"].get<std::string>() : j["kind"].dump());
  } catch (const InputError& e) {
    throw InputError(job_file.string() + ": key 'kind': " + e.what());
  }
  st.spec.config = j.value("config", "");
  st.spec.out = j.value("out", "");
  st.spec.leosim = j.value("leosim", "");
  st.spec.shards = j["shards"].get<int>();
  st.spec.cpus_per_task = j.value("cpus_per_task", 1);
  st.spec.partition = j.value("partition", "");
  st.spec.time_limit = j.value("time", "");
  st.spec.model = j.value("model", "");
  if (st.spec.shards < 1)
    throw InputError(job_file.string() + ": key 'shards': expected an integer >= 1, got " + std::to_string(st.spec.shards));
  auto stateOf = [&](const std::string& stem, std::string* note) {
    if (fs::exists(dir / "state" / (stem + ".done"))) return ShardState::kFinished;
    if (fs::exists(dir / "state" / (stem + ".started"))) {
      if (note) *note = readSmallFile(dir / "state" / (stem + ".started"));
      return ShardState::kStarted;
    }
    return ShardState::kNotStarted;
  };
  for (int i = 0; i < st.spec.shards; ++i) {
    std::string note;
    st.shards.push_back(stateOf("shard-" + std::to_string(i), &note));
    st.started_note.push_back(note);
  }
  st.finish = stateOf("finish", nullptr);
  return st;
}

}  // namespace leo::sim
