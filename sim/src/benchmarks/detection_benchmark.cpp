#include "leo/sim/benchmarks/detection_benchmark.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <fstream>

#include "leo/core/atomic_file.h"
#include "leo/core/build_info.h"
#include "leo/core/error.h"
#include "leo/detect/detections_csv.h"
#include "leo/detect/pipeline.h"
#include "leo/detect/ring_filter.h"
#include "leo/eventcam/io/event_files.h"
#include "leo/sim/config/config_reader.h"
#include "leo/sim/config/run_options_config.h"
#include "leo/sim/io/folder_name.h"
#include "leo/sim/truth/labels_csv.h"
#include "leo/sim/run/run.h"
#include "leo/sim/run/run_manifest.h"

namespace leo::sim {
namespace fs = std::filesystem;

DetectionBenchmarkSuite loadDetectionBenchmarkSuite(const fs::path& file) {
  DetectionBenchmarkSuite suite;
  suite.source_file = file;
  const ConfigNodePtr root_node = loadConfigFile(file);
  ConfigReader root(*root_node, "");
  ConfigReader b = root.section("benchmark");
  suite.name = b.requiredString("name");
  if (b.has("model")) suite.model = b.requiredPath("model");
  const auto items = b.sectionList("scenarios");
  if (items.empty()) b.fail("scenarios", "a list of at least one {name, scenario} map");
  for (auto s : items) {
    BenchmarkScenario bs;
    bs.name = s.requiredString("name");
    // Names become DIR/runs/NAME and DIR/scores/NAME.json; a leading dot would hide them.
    if (!isFolderName(bs.name) || bs.name[0] == '.') s.fail("name", "a folder name (letters, digits, '_', '-', '.')");
    for (const auto& other : suite.scenarios)
      if (other.name == bs.name) s.fail("name", "a name no other scenario uses");
    bs.scenario = std::make_shared<const Scenario>(loadScenario(s.requiredPath("scenario")));
    bs.run = bs.scenario->run;
    bs.hard_case = s.boolean("hard_case", bs.hard_case);
    readRunOptions(s, bs.run);
    suite.scenarios.push_back(std::move(bs));
  }
  rejectUnusedKeys(*root_node);
  return suite;
}

namespace {

bool sameTrajectory(const Scenario& a, const Scenario& b) {
  if (!a.trajectory || !b.trajectory) return false;
  const double t0 = std::min(a.startTime(), b.startTime()), t1 = std::max(a.endTime(), b.endTime());
  constexpr int kSamples = 129;
  constexpr double kSameJointsRad = 1e-9;  // one motion reached through two files differs only by round-off
  for (int i = 0; i < kSamples; ++i) {
    const double t = t0 + (t1 - t0) * i / (kSamples - 1);
    if ((a.jointsAt(t) - b.jointsAt(t)).cwiseAbs().maxCoeff() > kSameJointsRad) return false;
  }
  return true;
}

using Clock = std::chrono::steady_clock;

// The run a benchmark scenario's events come from. It has no model (the events do not depend on
// it, so every model is scored on the same run), no animation, and no APS frames but a hard case's
// (their saturation over the ring is what it reports beside the events).
std::pair<Scenario, RunOptions> benchmarkRun(const BenchmarkScenario& bs, int threads) {
  Scenario s = *bs.scenario;
  s.model.reset();
  // Nor do the detection settings change the events: they are left out of the run's identity, so
  // trying another detector setting re-scores the same run.
  if (s.resolved && s.resolved->kind == ConfigNode::Kind::kMap) {
    auto without_detect = std::make_shared<ConfigNode>(*s.resolved);
    auto& e = without_detect->entries;
    e.erase(std::remove_if(e.begin(), e.end(), [](const ConfigNode::Entry& x) { return x.key == "detect"; }), e.end());
    s.resolved = without_detect;
  }
  s.aps_enabled = bs.hard_case && s.aps_enabled;
  RunOptions o = bs.run;
  o.threads = threads;
  o.replace_other_run = true;  // its own folder: a run of an older build or other settings is remade
  o.write_animation = false;
  return {s, o};
}

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return nlohmann::json();
  const auto j = nlohmann::json::parse(in, nullptr, false);
  return j.is_discarded() ? nlohmann::json() : j;
}

// The identity of the finished run in `run_dir` when it is the one this build would make, or (with
// reuse_other_build) the same run made by another leosim build; null otherwise.
nlohmann::json usableRun(const fs::path& run_dir, const nlohmann::json& identity, bool reuse_other_build) {
  nlohmann::json key = finishedRunKey(run_dir);
  if (key.is_null()) return nullptr;
  if (key == identity) return key;
  if (!reuse_other_build || !key.is_object()) return nullptr;
  nlohmann::json a = key, b = identity;
  a.erase("git_hash"), b.erase("git_hash");
  return a == b ? key : nlohmann::json();
}

// The scenario's detection settings as written (they key its score, not its run).
nlohmann::json detectConfig(const Scenario& s) {
  const ConfigNode::Entry* e = s.resolved ? s.resolved->find("detect") : nullptr;
  return e ? configToJson(*e->value) : nlohmann::json(nullptr);
}

// The score file of one scenario, if this build made it, on the events of the run in use, with this
// model, match rule and detection settings.
std::optional<BenchmarkScenarioScore> readScore(const fs::path& file, const nlohmann::json& run_identity,
                                                const nlohmann::json& detect_config, const std::string& model_sha1,
                                                const EvaluationOptions& scoring) {
  const nlohmann::json j = readJson(file);
  // The detector is code too: a score made by another build is made again (in seconds; the run is kept).
  if (!j.is_object() || j.value("model_sha1", "") != model_sha1 || j.value("min_ellipse_iou", -1.0) != scoring.min_ellipse_iou ||
      j.value("run_identity", nlohmann::json()) != run_identity || j.value("detect_config", nlohmann::json()) != detect_config ||
      j.value("scored_by", "") != buildInfo().git_hash)
    return std::nullopt;
  BenchmarkScenarioScore s;
  s.name = j.at("scenario").get<std::string>();
  s.port_present = j.at("port_present").get<bool>();
  s.hard_case = j.value("hard_case", false);
  if (const auto ring = j.value("aps_ring_saturation", nlohmann::json()); ring.is_object())
    s.aps_ring_saturation = SaturationSummary{ring.at("mean_percent").get<double>(), ring.at("max_percent").get<double>(),
                                              ring.at("frames").get<std::size_t>()};
  s.detect_s = j.at("timing").at("detect_s").get<double>();
  std::vector<WindowScore> windows;
  for (const auto& w : j.at("windows")) windows.push_back(windowScoreFromJson(w));
  s.evaluation = tallyWindows(std::move(windows), scoring);
  return s;
}

// A run's APS frames' saturation over the ring (null where it has no frames or none saw the ring).
nlohmann::json apsRingSaturationJson(const fs::path& run_dir, bool aps) {
  if (!aps || !fs::exists(run_dir / "saturation.csv")) return nullptr;
  const auto ring = summariseSaturation(readSaturationCsv(run_dir / "saturation.csv"), &SaturationRow::ring_saturated_percent);
  if (!ring) return nullptr;
  return {{"mean_percent", ring->mean_percent}, {"max_percent", ring->max_percent}, {"frames", ring->frames}};
}

}  // namespace

const BenchmarkScenario* heldOutScenarioAlike(const Scenario& s, const DetectionBenchmarkSuite& suite) {
  for (const BenchmarkScenario& b : suite.scenarios)
    if (sameTrajectory(s, *b.scenario)) return &b;
  return nullptr;
}

DetectionBenchmarkResult runDetectionBenchmark(const DetectionBenchmarkSuite& suite, const fs::path& out,
                                               const DetectionBenchmarkOptions& options) {
  options.shard.check();
  options.scoring.check();
  const fs::path model = options.model.empty() ? suite.model.value_or(fs::path()) : options.model;
  if (model.empty()) throw InputError(suite.source_file.string() + ": the suite names no model (benchmark.model); give --model");
  // The model is read before any rendering: a bad file fails now, not after an hour of runs.
  const detect::RingFilter filter = detect::RingFilter::load(model);
  const std::string model_sha1 = detect::modelFileSha1(model);

  // What each scenario's run and score are keyed by, worked out once for both passes below.
  std::vector<nlohmann::json> run_identities, detect_configs;
  for (const BenchmarkScenario& bs : suite.scenarios) {
    const auto [s, o] = benchmarkRun(bs, options.threads);
    run_identities.push_back(runIdentity(s, o));
    detect_configs.push_back(detectConfig(*bs.scenario));
  }

  DetectionBenchmarkResult result;
  for (size_t k = 0; k < suite.scenarios.size(); ++k) {
    if (!options.shard.owns(k)) continue;
    const BenchmarkScenario& bs = suite.scenarios[k];
    const fs::path score_file = out / "scores" / (bs.name + ".json");
    const fs::path run_dir = out / "runs" / bs.name;
    nlohmann::json identity = usableRun(run_dir, run_identities[k], options.reuse_runs);
    if (!identity.is_null() && readScore(score_file, identity, detect_configs[k], model_sha1, options.scoring)) continue;
    const auto [s, o] = benchmarkRun(bs, options.threads);
    if (identity.is_null()) {
      spdlog::info("benchmark {}: scenario {} ({} of {})", suite.name, bs.name, k + 1, suite.scenarios.size());
      runScenario(s, o, run_dir);  // resumes an interrupted run
      identity = run_identities[k];
    }

    const eventcam::EventStream events = eventcam::readEvents(run_dir / "events.h5");
    const std::vector<LabelRow> labels = readLabelsCsv(run_dir / "labels.csv");
    const render::CameraModel camera(s.bench.camera);
    const auto t0 = Clock::now();
    const std::vector<detect::WindowDetection> detections = detect::DetectionPipeline(filter, camera, s.detection).run(events);
    const double detect_s = std::chrono::duration<double>(Clock::now() - t0).count();
    EvaluationOptions scoring = options.scoring;
    scoring.roll_symmetry_deg = s.detection.markers.symmetryDeg();
    const Evaluation ev = evaluateDetections(detections, labels, scoring);
    detect::writeDetectionsCsv(out / "scores" / (bs.name + ".detections.csv"), detections);
    nlohmann::json windows = nlohmann::json::array();
    for (const WindowScore& w : ev.windows) windows.push_back(windowScoreJson(w));
    const nlohmann::json score = {{"scenario", bs.name},
                                  {"scenario_file", bs.scenario->source_file.lexically_normal().generic_string()},
                                  {"port_present", s.bench.port.present},
                                  {"hard_case", bs.hard_case},
                                  {"aps_ring_saturation", apsRingSaturationJson(run_dir, s.aps_enabled)},
                                  {"model", model.lexically_normal().generic_string()},
                                  {"model_sha1", model_sha1},
                                  {"run_identity", identity},
                                  {"detect_config", detect_configs[k]},
                                  {"scored_by", buildInfo().git_hash},
                                  {"min_ellipse_iou", options.scoring.min_ellipse_iou},
                                  {"detection", ev.json()},
                                  {"windows", windows},
                                  {"timing", {{"detect_s", detect_s}}}};
    writeFileAtomically(score_file, score.dump(2) + "\n");
    ++result.scenarios_run;
  }
  // The report is rebuilt from the score files alone, so whichever shard finishes last writes
  // what a single process would.
  for (size_t k = 0; k < suite.scenarios.size(); ++k) {
    const std::string& name = suite.scenarios[k].name;
    const nlohmann::json identity = usableRun(out / "runs" / name, run_identities[k], options.reuse_runs);
    if (auto s = identity.is_null()
                     ? std::nullopt
                     : readScore(out / "scores" / (name + ".json"), identity, detect_configs[k], model_sha1, options.scoring))
      result.scores.push_back(std::move(*s));
    else
      result.missing.push_back(name);
  }
  writeBenchmarkReport(out, suite.name, fmt::format("{} (SHA-1 {})", model.filename().string(), model_sha1.substr(0, 12)), result.scores,
                       result.missing);
  return result;
}

}  // namespace leo::sim
