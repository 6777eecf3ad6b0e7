#pragma once
// `leosim dataset`: ring-filter training data made by leosim's own chain. Each sequence (a scenario
// over a time span) is run (render → lens → DVS); its events are cut into windows of N events; each
// window gives one sample: the event histogram and the ring label (3 px) at the window's mid time.
// DIR/sequences/NAME/ keeps each run (events, labels, summary) for inspection. A drawn sequence with
// more sensor draws keeps its frames until they have been through every draw's DVS too.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "leo/sim/benchmarks/detection_benchmark.h"
#include "leo/sim/datasets/dataset_draws.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/jobs/shard.h"

namespace leo::sim {

struct DatasetSequence {
  std::string name;
  std::shared_ptr<const Scenario> scenario;   // loaded (and so checked) with the dataset file
  RunOptions run;                             // the scenario's own run settings, overridden where the dataset says
  int events_per_window = 0;                  // 0: the dataset's
  std::vector<SensorDraw> more_sensor_draws;  // windows from these DVS draws over the run's frames too
};

struct DatasetConfig {
  std::filesystem::path source_file;
  int events_per_window = 20000;
  int label_thickness_px = 3;
  std::vector<DatasetSequence> sequences;  // listed ones
  // Drawn ones after them (dataset_draws.h): drawn when a build reaches them, so a config of
  // thousands loads at once.
  std::optional<RandomSequencesSpec> random;
  std::shared_ptr<const DetectionBenchmarkSuite> held_out;  // the suite no sequence may come from

  int sequenceCount() const { return static_cast<int>(sequences.size()) + (random ? random->count : 0); }
  std::string sequenceName(int k) const;
  // Sequence k: listed, or drawn (InputError when a drawn one follows a held-out trajectory).
  DatasetSequence sequence(int k) const;
};

DatasetConfig loadDatasetConfig(const std::filesystem::path& file);  // throws ConfigError
// Shard i of n builds the sequences k with k mod n = i (shard.h).
using DatasetShard = Shard;

struct DatasetBuildResult {
  int sequences_built = 0;           // by this call
  int samples = 0;                   // in samples.csv, over every sequence present
  std::vector<std::string> missing;  // sequences no shard has built yet
};

// Builds this shard's sequences (each a resumable run, then its samples and DIR/parts/NAME.csv),
// then rewrites DIR/samples.csv from every part present. A sequence whose part exists is skipped,
// so an interrupted build resumes.
DatasetBuildResult buildDataset(const DatasetConfig& config, const std::filesystem::path& out_dir, int threads,
                                const DatasetShard& shard = {});

}  // namespace leo::sim
