#include "leo/sim/datasets/dataset.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "leo/core/time.h"
#include "leo/detect/background_activity_filter.h"
#include "leo/detect/event_window.h"
#include "leo/detect/training_set.h"
#include "leo/eventcam/io/event_files.h"
#include "leo/eventcam/io/frame_source.h"
#include "leo/sim/benchmarks/detection_benchmark.h"
#include "leo/sim/config/augmentation_config.h"
#include "leo/sim/config/config_reader.h"
#include "leo/sim/config/run_options_config.h"
#include "leo/sim/truth/ring_truth.h"
#include "leo/sim/run/frames_to_events.h"
#include "leo/sim/run/run.h"
#include "leo/sim/config/scenario.h"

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
  // The held-out benchmark no training data may touch: by default the one shipped beside the
  // dataset configs, when it is there; `held_out: none` turns the check off.
  std::optional<fs::path> suite;
  if (!d.has("held_out")) {
    if (const fs::path shipped = file.parent_path() / ".." / "benchmarks" / "detection" / "suite.yaml"; fs::exists(shipped))
      suite = shipped;
  } else if (d.requiredString("held_out") != "none") {
    suite = d.requiredPath("held_out");
  }
  if (suite) c.held_out = std::make_shared<const DetectionBenchmarkSuite>(loadDetectionBenchmarkSuite(*suite));
  const DetectionBenchmarkSuite* held_out = c.held_out.get();
  if (d.has("random_sequences")) c.random = readRandomSequences(d.section("random_sequences"));
  const auto items = d.sectionList("sequences");
  if (items.empty() && !c.random) d.fail("sequences", "a list of at least one {name, scenario} map (or random_sequences)");
  for (auto s : items) {
    DatasetSequence seq;
    seq.name = s.requiredString("name");
    Scenario scenario = loadScenario(s.requiredPath("scenario"));
    // Variety on top of the scenario: an augmentation panel, and negatives without the port.
    if (s.has("augmentation")) readAugmentationChoice(s, "augmentation", "augmentation_placement", scenario.look.augmentation);
    scenario.bench.port.present = s.boolean("port", scenario.bench.port.present);
    // The run's manifest and resume key say what the dataset changed.
    if (s.has("augmentation") || s.has("port"))
      scenario.variant = fmt::format("dataset: augmentation {} ({}), port {}", scenario.look.augmentation.panel,
                                     scenario.look.augmentation.placementName(), scenario.bench.port.present ? "present" : "absent");
    if (held_out)
      if (const BenchmarkScenario* b = heldOutScenarioAlike(scenario, *held_out))
        s.failAtField(
            "scenario",
            fmt::format("a scenario off the held-out detection benchmark ({})", held_out->source_file.lexically_normal().string()),
            fmt::format("one that moves along the trajectory of its scenario '{}' ({})", b->name,
                        b->scenario->source_file.lexically_normal().string()));
    seq.scenario = std::make_shared<const Scenario>(std::move(scenario));
    seq.run = seq.scenario->run;  // the starting point the dataset's keys override
    readRunOptions(s, seq.run);
    for (const auto& other : c.sequences)
      if (other.name == seq.name) s.fail("name", "a name no other sequence uses");
    c.sequences.push_back(seq);
  }
  rejectUnusedKeys(*root_node);
  return c;
}

std::string DatasetConfig::sequenceName(int k) const {
  return k < static_cast<int>(sequences.size()) ? sequences[static_cast<size_t>(k)].name
                                                : fmt::format("random_{:05d}", k - static_cast<int>(sequences.size()));
}

DatasetSequence DatasetConfig::sequence(int k) const {
  if (k < static_cast<int>(sequences.size())) return sequences[static_cast<size_t>(k)];
  DrawnSequence drawn = drawSequence(*random, k - static_cast<int>(sequences.size()));
  if (held_out)
    if (const BenchmarkScenario* b = heldOutScenarioAlike(drawn.scenario, *held_out))
      throw InputError(fmt::format(
          "{}: random_sequences drew {} along the trajectory of the held-out benchmark scenario '{}' ({}); change random_sequences.seed",
          source_file.string(), drawn.name, b->name, b->scenario->source_file.string()));
  return {drawn.name, std::make_shared<const Scenario>(std::move(drawn.scenario)), drawn.run, drawn.events_per_window,
          std::move(drawn.more_sensor_draws)};
}

namespace {

// The windows the detector would see in `events` (cut from what its noise filter passes), each
// written as a sample with its labels and truth, appended to `infos`.
void appendWindowSamples(const DatasetConfig& config, const fs::path& out, const Scenario& s, const std::string& sequence,
                         eventcam::EventStream events, int events_per_window, std::vector<detect::TrainingSampleInfo>& infos) {
  const render::CameraModel camera(s.bench.camera);
  if (s.detection.noise_filter.enabled)
    events = detect::filterBackgroundActivity(events, camera.width(), camera.height(), s.detection.noise_filter);
  detect::EventWindowOptions wo;
  wo.events_per_window = events_per_window;
  for (const auto& w : detect::splitIntoWindows(events, wo)) {
    const double t_mid = 0.5 * nsToSeconds(w.t_start_ns + w.t_end_ns);
    const Eigen::Isometry3d cam_from_ring = s.camFromRingAt(t_mid);
    const cv::Mat label = drawRingLabel(camera, cam_from_ring, s.bench.port, config.label_thickness_px);
    const cv::Mat markers = drawMarkerLabel(camera, cam_from_ring, s.bench.port);
    detect::TrainingSample sample{
        camera.width(), camera.height(), detect::eventHistogram(events, w, camera.width(), camera.height()), {}, {}, sequence};
    sample.label.assign(label.datastart, label.dataend);
    sample.marker_label.assign(markers.datastart, markers.dataend);
    for (auto* mask : {&sample.label, &sample.marker_label})
      for (auto& v : *mask) v = v ? 1 : 0;
    const std::string file = detect::trainingSampleFile(sequence, static_cast<int>(infos.size()));
    detect::writeTrainingSample(out, file, sample);
    const RingTruth truth = computeRingTruth(camera, cam_from_ring, s.bench.port);
    detect::SampleTruth g;
    g.visible = truth.visible;
    g.t_m = cam_from_ring.translation();
    g.q = Eigen::Quaterniond(cam_from_ring.linear());
    g.ellipse_valid = truth.ellipse_valid;
    g.ellipse = truth.ellipse;
    infos.push_back({file, sequence, nsToSeconds(w.t_start_ns), nsToSeconds(w.t_end_ns), g});
  }
}

// The events of another DVS draw over a finished run's frames (bit for bit what the run would have
// given with that DVS: cli_test's EventsFromARunsOwnFramesEqualTheRunsEvents).
eventcam::EventStream eventsOfSensorDraw(const fs::path& frames, const Scenario& s, const SensorDraw& draw, int threads) {
  const render::CameraModel camera(s.bench.camera);
  eventcam::FrameSourceOptions so;
  so.width = camera.width(), so.height = camera.height();
  const auto source = eventcam::openFrameSource(frames, so);
  FramesToEventsOptions fo;
  fo.threads = threads;
  return framesToEvents(*source, s, draw.dvs, fo).events;
}

}  // namespace

DatasetBuildResult buildDataset(const DatasetConfig& config, const fs::path& out, int threads, const DatasetShard& shard) {
  shard.check();
  DatasetBuildResult result;
  for (int k = 0; k < config.sequenceCount(); ++k) {
    const fs::path part = out / "parts" / (config.sequenceName(k) + ".csv");
    if (!shard.owns(static_cast<size_t>(k)) || fs::exists(part)) continue;
    const DatasetSequence seq = config.sequence(k);
    // Training data is events only: no APS frames, no animation.
    Scenario s = *seq.scenario;
    s.aps_enabled = false;
    const fs::path run_dir = out / "sequences" / seq.name;
    RunOptions o = seq.run;
    o.threads = threads;
    o.replace_other_run = true;  // its own folder: a run of an older build or other settings is remade
    o.write_animation = false;
    o.write_frames = !seq.more_sensor_draws.empty();
    runScenario(s, o, run_dir);  // resumes an interrupted sequence, returns at once for a finished one
    std::vector<detect::TrainingSampleInfo> infos;
    appendWindowSamples(config, out, s, seq.name, eventcam::readEvents(run_dir / "events.h5"),
                        seq.events_per_window > 0 ? seq.events_per_window : config.events_per_window, infos);
    for (const SensorDraw& draw : seq.more_sensor_draws)
      appendWindowSamples(config, out, s, seq.name, eventsOfSensorDraw(run_dir / "frames", s, draw, threads), draw.events_per_window,
                          infos);
    const render::CameraModel camera(s.bench.camera);
    // The part file comes last: a sequence counts as done only once all its samples are written.
    detect::writeTrainingIndex(part, infos, camera.width(), camera.height());
    // Only now: an interrupted build still finds the frames its part needs.
    if (o.write_frames) fs::remove_all(run_dir / "frames");
    ++result.sequences_built;
  }
  // The index lists every sequence whose part is present, in the config's order, so shards built into
  // one folder give exactly the index one build would.
  std::vector<detect::TrainingSampleInfo> all;
  int width = 0, height = 0;
  for (int k = 0; k < config.sequenceCount(); ++k) {
    const fs::path part = out / "parts" / (config.sequenceName(k) + ".csv");
    if (!fs::exists(part)) {
      result.missing.push_back(config.sequenceName(k));
      continue;
    }
    int w = 0, h = 0;
    const auto infos = detect::readTrainingIndex(part, &w, &h);
    if (!infos.empty()) width = w, height = h;
    all.insert(all.end(), infos.begin(), infos.end());
  }
  detect::writeTrainingIndex(out / "samples.csv", all, width, height);
  result.samples = static_cast<int>(all.size());
  return result;
}

}  // namespace leo::sim
