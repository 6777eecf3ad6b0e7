#pragma once
// Resumable runs. A run is cut into segments; when a segment is finished its results and the
// simulation state at its end go into DIR/.resume/NNNN/ (events.npy, labels.csv, saturation.csv,
// info.json, and state.bin written last: a segment without state.bin is unfinished and redone).
// DIR/.resume/key.json records what run this is, so a rerun with other settings is refused instead
// of mixing two runs. The folder is removed once the run's outputs are written.
#include <filesystem>
#include <functional>
#include <istream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "leo/eventcam/event.h"
#include "leo/sim/truth/labels_csv.h"
#include "leo/sim/run/saturation_csv.h"

namespace leo::sim {

struct RunSegment {
  eventcam::EventStream events;
  std::vector<LabelRow> labels;
  std::vector<SaturationRow> saturation;
  nlohmann::json info;  // timings, frame counts by reason
};

class RunCheckpoint {
 public:
  // Throws InputError when run_dir/.resume holds a run with another key.
  RunCheckpoint(const std::filesystem::path& run_dir, const nlohmann::json& key);
  // Whether run_dir/.resume holds an unfinished run with another key (the constructor's refusal).
  static bool holdsOtherRun(const std::filesystem::path& run_dir, const nlohmann::json& key);
  // Finished segments, counted from 0 without a gap.
  int finishedSegments() const;
  void writeSegment(int index, const RunSegment& segment, const std::function<void(std::ostream&)>& write_state) const;
  RunSegment readSegment(int index) const;
  void readState(int index, const std::function<void(std::istream&, const std::string& what)>& read_state) const;
  void remove() const;
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path segmentDir(int index) const;
  std::filesystem::path dir_;
};

}  // namespace leo::sim
