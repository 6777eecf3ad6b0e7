// `leosim slurm`: the scripts it writes, run here the way Slurm runs them (one process per array
// index, then the finish job), give the single-process build; the status is read from the folder.
// tests/slurm/ runs the same scripts on a real single-host cluster.
#include "leo/sim/jobs/slurm_job.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "leo/core/error.h"
#include "leo/sim/datasets/dataset.h"
#include "temp_dir.h"
#include "tiny_dataset.h"

namespace leo::sim {
namespace {
namespace fs = std::filesystem;
using leo::testing::TempDir;

int runScript(const fs::path& script, const std::string& env) {
  return std::system(("cd / && " + env + " bash '" + script.string() + "' > /dev/null 2>&1").c_str());
}

SlurmJobSpec spec(const fs::path& config, const fs::path& out) {
  SlurmJobSpec s;
  s.kind = SlurmJobKind::kDataset;
  s.config = config;
  s.out = out;
  s.leosim = LEOSIM_CLI_PATH;
  s.shards = 2;
  s.cpus_per_task = 1;
  s.partition = "debug";
  s.time_limit = "00:10:00";
  return s;
}

TEST(SlurmJob, ArrayTasksThenFinishEqualOneBuild) {
  TempDir dir;
  const fs::path config = leo::testing::writeTinyDatasetConfig(dir), whole = dir.path() / "whole", out = dir.path() / "sharded";
  ASSERT_TRUE(buildDataset(loadDatasetConfig(config), whole, 1).missing.empty());

  const SlurmJobFiles files = writeSlurmJob(spec(config, out));
  const std::string array = leo::testing::readFile(files.array_script);
  for (const char* line : {"#SBATCH --array=0-1\n", "#SBATCH --cpus-per-task=1\n", "#SBATCH --partition=debug\n",
                           "#SBATCH --time=00:10:00\n", "--shard \"$shard/2\""})
    EXPECT_NE(array.find(line), std::string::npos) << line;
  EXPECT_NE(leo::testing::readFile(files.submit_script).find("--dependency=afterok:$array"), std::string::npos);
  SlurmJobStatus st = readSlurmJobStatus(out);
  EXPECT_EQ(st.toResubmit(), (std::vector<int>{0, 1}));

  // Outside a job array the script refuses to guess its shard.
  EXPECT_NE(runScript(files.array_script, ""), 0);
  ASSERT_EQ(runScript(files.array_script, "SLURM_ARRAY_TASK_ID=1 SLURM_CPUS_PER_TASK=1"), 0);
  st = readSlurmJobStatus(out);
  EXPECT_EQ(st.shards[1], ShardState::kFinished);
  EXPECT_EQ(st.shards[0], ShardState::kNotStarted);
  EXPECT_EQ(st.toResubmit(), (std::vector<int>{0}));
  // A task that died after it started: its state says so, and it is submitted again.
  std::ofstream(out / "slurm/state/shard-0.started") << "job 7_0 on node at now\n";
  st = readSlurmJobStatus(out);
  EXPECT_EQ(st.shards[0], ShardState::kStarted);
  EXPECT_EQ(st.started_note[0], "job 7_0 on node at now");
  ASSERT_EQ(runScript(files.array_script, "SLURM_ARRAY_TASK_ID=0 SLURM_CPUS_PER_TASK=1"), 0);
  ASSERT_EQ(runScript(files.finish_script, "SLURM_CPUS_PER_TASK=1"), 0);
  st = readSlurmJobStatus(out);
  EXPECT_TRUE(st.toResubmit().empty());
  EXPECT_EQ(st.finish, ShardState::kFinished);

  EXPECT_EQ(leo::testing::readFile(out / "samples.csv"), leo::testing::readFile(whole / "samples.csv"));
  for (const auto& e : fs::recursive_directory_iterator(whole / "samples"))
    if (e.is_regular_file()) {
      const fs::path rel = fs::relative(e.path(), whole);
      EXPECT_TRUE(leo::testing::readFile(out / rel) == leo::testing::readFile(e.path())) << rel;
    }

  // A job of other settings over the old one starts from a clean state.
  SlurmJobSpec three = spec(config, out);
  three.shards = 3;
  writeSlurmJob(three);
  EXPECT_EQ(readSlurmJobStatus(out).toResubmit(), (std::vector<int>{0, 1, 2}));
}

void expectInputError(const SlurmJobSpec& s, const std::string& message) {
  try {
    writeSlurmJob(s);
    FAIL() << "expected: " << message;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(SlurmJob, BadRequestsNameTheOption) {
  TempDir dir;
  const fs::path config = leo::testing::writeTinyDatasetConfig(dir), out = dir.path() / "out";
  SlurmJobSpec s = spec(config, out);
  s.shards = 0;
  expectInputError(s, "--shards: expected an integer in 1..100000, got 0");
  s = spec(config, out);
  s.cpus_per_task = 0;
  expectInputError(s, "--cpus-per-task: expected an integer in 1..4096, got 0");
  s = spec(config, out);
  s.partition = "a b";
  expectInputError(s, "--partition: expected one word for #SBATCH (no spaces, quotes or #), got 'a b'");
  s = spec(config, out);
  s.time_limit = "1:00\n#SBATCH --x";
  expectInputError(s, "--time: expected one word for #SBATCH");
  s = spec(config, dir.write("file", "x"));
  expectInputError(s, "--out names a file, expected a folder");
  s = spec(config, out);
  s.leosim = dir.path() / "no-such-leosim";
  expectInputError(s, "--leosim: expected the leosim executable");
  // The config is read as the tasks would read it, before anything is written.
  s = spec(dir.write("bad.yaml", "dataset:\n  sequencez: []\n"), out);
  expectInputError(s, "bad.yaml:2:");
  EXPECT_FALSE(fs::exists(out / "slurm"));
  EXPECT_THROW(parseSlurmJobKind("train"), InputError);
  try {
    readSlurmJobStatus(dir.path());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("job.json: no Slurm job here"), std::string::npos) << e.what();
  }
  dir.write("broken/slurm/job.json", "{\"kind\": \"dataset\"}");
  EXPECT_THROW(readSlurmJobStatus(dir.path() / "broken"), InputError);
}

}  // namespace
}  // namespace leo::sim
