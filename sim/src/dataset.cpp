#include "leo/sim/dataset.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "leo/detect/event_window.h"
#include "leo/detect/training_set.h"
#include "leo/eventcam/io/event_files.h"
#include "leo/sim/config/config_reader.h"
#include "leo/sim/config/run_options_config.h"
#include "leo/sim/ring_truth.h"
#include "leo/sim/run.h"
#include "leo/sim/scenario.h"

namespace leo::sim {
namespace fs = std::filesystem;

DatasetConfig loadDatasetConfig(const fs::path& file) {
  DatasetConfig c;
  c.source_file = file;
  const ConfigNodePtr root_node = loadConfigFile(file);
  ConfigReader root(*root_node, "");
  ConfigReader d = root.section("dataset");
  c.events_per_window = d.integer("events_per_window", c.events_per_window);
  if (c.events_per_window < 100) d.fail("events_per_window", "an integer >= 100");
  c.label_thickness_px = d.integer("label_thickness_px", c.label_thickness_px);
  if (c.label_thickness_px < 1 || c.label_thickness_px > 50) d.fail("label_thickness_px", "an integer in 1..50");
  const auto items = d.sectionList("sequences");
  if (items.empty()) d.fail("sequences", "a list of at least one {name, scenario} map");
  for (auto s : items) {
    DatasetSequence seq;
    seq.name = s.requiredString("name");
    seq.scenario = std::make_shared<const Scenario>(loadScenario(s.requiredPath("scenario")));
    seq.run = seq.scenario->run;  // the starting point the dataset's keys override
    readRunOptions(s, seq.run);
    for (const auto& other : c.sequences)
      if (other.name == seq.name) s.fail("name", "a name no other sequence uses");
    c.sequences.push_back(seq);
  }
  rejectUnusedKeys(*root_node);
  return c;
}

int buildDataset(const DatasetConfig& config, const fs::path& out, int threads) {
  std::vector<detect::TrainingSampleInfo> infos;
  int index = 0, width = 0, height = 0;
  for (const DatasetSequence& seq : config.sequences) {
    const Scenario& s = *seq.scenario;
    const fs::path run_dir = out / "sequences" / seq.name;
    if (!fs::exists(run_dir / "summary.json")) {
      RunOptions o = seq.run;
      o.threads = threads;
      runScenario(s, o, run_dir);
    } else {
      spdlog::info("{}: already run, reusing {}", seq.name, run_dir.string());
    }
    const eventcam::EventStream events = eventcam::readEvents(run_dir / "events.h5");
    const render::CameraModel camera(s.bench.camera);
    width = camera.width(), height = camera.height();
    detect::EventWindowOptions wo;
    wo.events_per_window = config.events_per_window;
    for (const auto& w : detect::splitIntoWindows(events, wo)) {
      const double t_mid = 0.5 * static_cast<double>(w.t_start_ns + w.t_end_ns) * 1e-9;
      const cv::Mat label = drawRingLabel(camera, s.camFromRingAt(t_mid), s.bench.port, config.label_thickness_px);
      detect::TrainingSample sample{width, height, detect::eventHistogram(events, w, width, height), {}, seq.name};
      sample.label.assign(label.datastart, label.dataend);
      for (auto& v : sample.label) v = v ? 1 : 0;
      detect::writeTrainingSample(out, index++, sample);
      infos.push_back({seq.name, static_cast<double>(w.t_start_ns) * 1e-9, static_cast<double>(w.t_end_ns) * 1e-9});
    }
  }
  detect::writeTrainingIndex(out, infos, width, height);
  return index;
}

}  // namespace leo::sim
