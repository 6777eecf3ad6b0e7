#include "leo/sim/run/run.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <fstream>

#include "leo/core/atomic_file.h"
#include "leo/core/build_info.h"
#include "leo/core/error.h"
#include "leo/core/output_folder.h"
#include "leo/core/time.h"
#include "leo/sim/bench/bench_scene.h"
#include "leo/sim/run/run_checkpoint.h"
#include "leo/sim/run/run_manifest.h"
#include "leo/sim/run/run_size.h"
#include "leo/sim/run/sensor_chain.h"
#include "leo/sim/config/option_json.h"
#include "leo/sim/report/report.h"
#include "run_steps.h"

namespace leo::sim {
namespace fs = std::filesystem;

nlohmann::json runIdentity(const Scenario& s, const RunOptions& o) {
  return {{"config", s.resolved ? configToJson(*s.resolved) : nlohmann::json(nullptr)},
          {"seed", s.seed},
          {"variant", s.variant},
          {"run", optionsJson(o)},  // the values used, as the manifest's options.run
          {"git_hash", buildInfo().git_hash}};
}

nlohmann::json finishedRunKey(const fs::path& out) {
  if (!fs::exists(out / "summary.json") || fs::exists(out / ".resume")) return nullptr;
  std::ifstream m(out / "manifest.json");
  const auto manifest = nlohmann::json::parse(m, nullptr, false);
  return !manifest.is_discarded() && manifest.is_object() ? manifest.value("resume_key", nlohmann::json()) : nlohmann::json();
}

std::optional<nlohmann::json> finishedRunSummary(const fs::path& out, const nlohmann::json& identity) {
  if (finishedRunKey(out) != identity) return std::nullopt;
  std::ifstream j(out / "summary.json");
  auto summary = nlohmann::json::parse(j, nullptr, false);
  if (summary.is_discarded()) return std::nullopt;
  return summary;
}

namespace {
void removeRunFiles(const fs::path& out) {
  // What a run writes, and nothing else the folder may hold: a stale events.txt beside a new
  // events.h5 would pass for the new run's.
  for (const char* name :
       {"summary.json", "manifest.json", "events.h5", "events.txt", "events.npy", "events.aedat4", "events.bag", "labels.csv",
        "saturation.csv", "detections.csv", "detections_timing.csv", "report.html", "aps", "frames", "plots", ".resume"}) {
    std::error_code ec;
    fs::remove_all(out / name, ec);
    if (ec) throw InputError(fmt::format("{}: cannot remove the old run's {} ({})", out.string(), name, ec.message()));
  }
}

// A folder holding another run is refused, or with --replace emptied; then made ready.
void prepareRunFolder(const fs::path& out, const nlohmann::json& key, const RunOptions& o) {
  if (!finishedRunKey(out).is_null()) {
    if (!o.replace_other_run)
      throw InputError(
          fmt::format("{}: holds a finished run with other settings (config, seed, run options or build); "
                      "give another --out, or --replace to remove it and run these",
                      out.string()));
    removeRunFiles(out);
  } else if (o.replace_other_run && RunCheckpoint::holdsOtherRun(out, key)) {
    removeRunFiles(out);
  }
  prepareOutputFolder(out);
}

}  // namespace

std::optional<detect::RingFilter> checkRunInputs(const Scenario& s, const RunOptions& o) {
  checkRunSize(s, o);
  checkBenchTextures(s.look);
  if (!s.model) return std::nullopt;
  return detect::RingFilter::load(*s.model);
}

RunSummary runScenario(const Scenario& s, const RunOptions& o, const fs::path& out) {
  o.check();
  const auto t_begin = run_steps::Clock::now();
  const nlohmann::json key = runIdentity(s, o);
  // A finished run of the same settings is not redone.
  if (auto summary = finishedRunSummary(out, key)) {
    spdlog::info("{}: already finished with these settings; nothing to do", out.string());
    return {std::move(*summary)};
  }
  // Everything that can fail on the user's input fails here, before a frame is rendered.
  const std::optional<detect::RingFilter> filter = checkRunInputs(s, o);
  prepareRunFolder(out, key, o);
  const RunCheckpoint checkpoint(out, key);
  RunManifest manifest("run", s.source_file, s.resolved.get(), s.seed);
  nlohmann::json options = scenarioOptionsJson(s);
  options["run"] = key.at("run");  // the run's own, after the command line's
  manifest.set("options", std::move(options));
  if (!s.variant.empty()) manifest.set("variant", s.variant);
  manifest.set("resume_key", key);
  manifest.write(out, false);

  const std::int64_t start_ns = secondsToNs(o.start_s), end_ns = secondsToNs(o.end_s >= 0.0 ? o.end_s : s.endTime());
  eventcam::DvsOptions dvs_options = s.dvs;
  dvs_options.threads = o.threads;
  SensorChain sensor(s, dvs_options, s.aps_enabled, start_ns);
  const run_steps::RunPlan plan = run_steps::planRun(o, sensor.aps(), start_ns, end_ns);
  const int resumed = run_steps::simulateSegments(s, o, out, plan, checkpoint, sensor);

  const run_steps::RunRecord record = run_steps::assembleSegments(checkpoint, static_cast<int>(plan.segment_ends_ns.size()));
  const render::CameraModel camera(s.bench.camera);
  nlohmann::json outputs = run_steps::writeRunFiles(s, o, out, record, camera, s.aps_enabled);
  // Detection on the event stream, scored against the ground truth at each window's mid time.
  run_steps::DetectionOutcome detection;
  if (filter) detection = run_steps::detectAndScore(s, *filter, camera, record, out, outputs);
  run_steps::writeRunPlots(s, o, out, record, camera, s.aps_enabled, detection, outputs);

  RunSummary summary;
  summary.json =
      run_steps::summaryJson(s, o, plan, record, s.aps_enabled, detection, run_steps::seconds(run_steps::Clock::now() - t_begin), resumed);
  writeFileAtomically(out / "summary.json", summary.json.dump(2) + "\n");
  // The page a user opens first, from the files just written (as `leosim report` makes it).
  writeRunPage(out, out / "report.html");
  outputs["report"] = "report.html";
  manifest.set("outputs", outputs);
  manifest.write(out, true);
  checkpoint.remove();
  return summary;
}

}  // namespace leo::sim
