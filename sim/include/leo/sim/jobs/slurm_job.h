#pragma once
// `leosim slurm`: a sharded job (dataset build, lighting study, detection benchmark) as a Slurm job
// array, one shard per array task (`--shard i/N`, i = SLURM_ARRAY_TASK_ID), and a finish job that
// runs after the whole array succeeded (the same command without a shard: every item is done, so it
// only writes the index or table). Everything the cluster needs lives in OUT/slurm/:
//   job.json        what was asked (kind, config, shards, the leosim binary)
//   array.sbatch    the job array;  finish.sbatch  the finish job;  submit.sh  both, chained
//   logs/           one log per task;  state/  shard-I.started / shard-I.done, finish.*
// A task that dies is re-run by submitting its index again (`sbatch --array=I array.sbatch`); the
// shard's finished items are not redone (each command's own resume), so the set ends with the bytes
// a single process gives. The state files let `leosim slurm status` say, from the folder alone, which
// shards finished, which started and did not finish, and which never started.
#include <filesystem>
#include <string>
#include <vector>

namespace leo::sim {

enum class SlurmJobKind { kDataset, kStudy, kBenchmark };
// A word for sh: single-quoted, with embedded quotes closed, escaped and reopened.
std::string shellQuote(const std::string& word);

SlurmJobKind parseSlurmJobKind(const std::string& text);  // "dataset", "study", "benchmark"; throws InputError
const char* slurmJobKindName(SlurmJobKind kind);

struct SlurmJobSpec {
  SlurmJobKind kind = SlurmJobKind::kDataset;
  std::filesystem::path config, out, leosim;  // made absolute when written
  int shards = 2;
  std::string partition, time_limit;  // #SBATCH --partition / --time, when given
  int cpus_per_task = 2;
  std::string model;   // benchmark only: --model
  void check() const;  // InputError naming the option
};

struct SlurmJobFiles {
  std::filesystem::path dir, array_script, finish_script, submit_script;
};

// Validates the spec (the config is read as its command would read it) and writes OUT/slurm/.
SlurmJobFiles writeSlurmJob(const SlurmJobSpec& spec);

enum class ShardState { kFinished, kStarted, kNotStarted };
struct SlurmJobStatus {
  SlurmJobSpec spec;
  std::vector<ShardState> shards;
  std::vector<std::string> started_note;  // per shard: what its .started file says (job, host, time)
  ShardState finish = ShardState::kNotStarted;
  std::vector<int> toResubmit() const;  // started-and-unfinished or never-started shards
};
// From OUT/slurm/ alone; throws InputError when OUT holds no Slurm job.
SlurmJobStatus readSlurmJobStatus(const std::filesystem::path& out);

}  // namespace leo::sim
