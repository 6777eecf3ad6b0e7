#pragma once
// `leosim dataset`: ring-filter training data made by leosim's own chain. Each sequence (a scenario
// over a time span) is run (render → lens → DVS); its events are cut into windows of N events; each
// window gives one sample: the event histogram and the ring label (3 px) at the window's mid time.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "leo/sim/scenario.h"

namespace leo::sim {

struct DatasetSequence {
  std::string name;
  std::shared_ptr<const Scenario> scenario;  // loaded (and so checked) with the dataset file
  RunOptions run;  // the scenario's own run settings, overridden where the dataset says
};

struct DatasetConfig {
  std::filesystem::path source_file;
  int events_per_window = 20000;
  int label_thickness_px = 3;
  std::vector<DatasetSequence> sequences;
};

DatasetConfig loadDatasetConfig(const std::filesystem::path& file);  // throws ConfigError
// Returns the number of samples written. Sequences already run (their summary.json exists) are not
// run again, so an interrupted dataset resumes.
int buildDataset(const DatasetConfig& config, const std::filesystem::path& out_dir, int threads);

}  // namespace leo::sim
