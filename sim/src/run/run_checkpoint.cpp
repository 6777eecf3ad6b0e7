#include "leo/sim/run/run_checkpoint.h"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "leo/core/atomic_file.h"
#include "leo/core/error.h"
#include "leo/eventcam/io/event_files.h"

namespace leo::sim {
namespace fs = std::filesystem;

bool RunCheckpoint::holdsOtherRun(const fs::path& run_dir, const nlohmann::json& key) {
  const fs::path key_file = run_dir / ".resume" / "key.json";
  if (!fs::exists(key_file)) return false;
  std::ifstream in(key_file);
  return nlohmann::json::parse(in, nullptr, false) != key;
}

RunCheckpoint::RunCheckpoint(const fs::path& run_dir, const nlohmann::json& key) : dir_(run_dir / ".resume") {
  const fs::path key_file = dir_ / "key.json";
  if (fs::exists(key_file)) {
    if (holdsOtherRun(run_dir, key))
      throw InputError(
          fmt::format("{}: holds an unfinished run with other settings (config, seed, run options or build); "
                      "rerun it with those, or --replace to remove it and run these",
                      run_dir.string()));
    return;
  }
  fs::create_directories(dir_);
  writeFileAtomically(key_file, key.dump(2) + "\n");
}

fs::path RunCheckpoint::segmentDir(int index) const { return dir_ / fmt::format("{:04d}", index); }

int RunCheckpoint::finishedSegments() const {
  int n = 0;
  while (fs::exists(segmentDir(n) / "state.bin")) ++n;
  return n;
}

void RunCheckpoint::writeSegment(int index, const RunSegment& seg, const std::function<void(std::ostream&)>& write_state) const {
  const fs::path d = segmentDir(index);
  fs::create_directories(d);
  eventcam::writeEventsNpy(d / "events.npy", seg.events);
  writeLabelsCsv(d / "labels.csv", seg.labels);
  writeSaturationCsv(d / "saturation.csv", seg.saturation);
  writeFileAtomically(d / "info.json", seg.info.dump(2) + "\n");
  writeFileAtomically(d / "state.bin", [&](std::ostream& out) { write_state(out); });  // last: marks the segment finished
}

RunSegment RunCheckpoint::readSegment(int index) const {
  const fs::path d = segmentDir(index);
  RunSegment seg;
  seg.events = eventcam::readEventsNpy(d / "events.npy");
  seg.labels = readLabelsCsv(d / "labels.csv");
  seg.saturation = readSaturationCsv(d / "saturation.csv");
  std::ifstream in(d / "info.json");
  seg.info = nlohmann::json::parse(in, nullptr, false);
  if (seg.info.is_discarded()) throw InputError((d / "info.json").string() + ": unreadable resume info");
  return seg;
}

void RunCheckpoint::readState(int index, const std::function<void(std::istream&, const std::string&)>& read_state) const {
  const fs::path f = segmentDir(index) / "state.bin";
  std::ifstream in(f, std::ios::binary);
  if (!in) throw InputError(f.string() + ": cannot open resume state");
  read_state(in, f.string());
}

void RunCheckpoint::remove() const { fs::remove_all(dir_); }

}  // namespace leo::sim
