#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "commands.h"
#include "leo/core/output_folder.h"
#include "leo/core/error.h"
#include "leo/core/progress.h"
#include "leo/sim/truth/labels_csv.h"
#include "leo/sim/io/png_file.h"
#include "leo/sim/run/run_manifest.h"
#include "leo/sim/config/scenario.h"
#include "time_list.h"

namespace leo::cli {
namespace fs = std::filesystem;

namespace {
struct TruthArgs {
  std::string scenario, out, times;
  double rate_hz = 30.0;
  bool masks = false;
  int thickness_px = 3;
};

int runTruth(const TruthArgs& a) {
  const sim::Scenario s = sim::loadScenario(a.scenario);
  const std::vector<double> times =
      a.times.empty() ? timesAtRate(s.startTime(), s.endTime(), a.rate_hz) : parseTimeList("--times", a.times);
  if (a.thickness_px < 1 || a.thickness_px > 50)
    throw InputError("--thickness-px: expected an integer in 1..50, got " + std::to_string(a.thickness_px));
  const fs::path out(a.out);
  prepareOutputFolder(out);
  sim::RunManifest manifest("truth", a.scenario, s.resolved.get(), s.seed);
  manifest.set("times", {{"count", times.size()}, {"rate_hz", a.times.empty() ? nlohmann::json(a.rate_hz) : nlohmann::json(nullptr)}});
  manifest.write(out, false);

  const render::CameraModel camera(s.bench.camera);
  std::vector<sim::LabelRow> rows;
  rows.reserve(times.size());
  Progress progress("truth", times.size(), "samples");
  for (size_t i = 0; i < times.size(); ++i) {
    const Eigen::Isometry3d cam_from_ring = s.camFromRingAt(times[i]);
    rows.push_back({times[i], sim::computeRingTruth(camera, cam_from_ring, s.bench.port)});
    if (a.masks) {
      sim::writePngAtomically(out / "masks" / fmt::format("ring_{:06d}.png", i),
                              sim::drawRingLabel(camera, cam_from_ring, s.bench.port, a.thickness_px));
      sim::writePngAtomically(out / "masks" / fmt::format("markers_{:06d}.png", i),
                              sim::drawMarkerLabel(camera, cam_from_ring, s.bench.port));
    }
    progress.advance();
  }
  progress.finish();
  sim::writeLabelsCsv(out / "labels.csv", rows);
  size_t visible = 0;
  for (const auto& r : rows) visible += r.truth.visible ? 1 : 0;
  manifest.set("outputs", {{"labels", "labels.csv"}, {"masks", a.masks ? nlohmann::json("masks/") : nlohmann::json(nullptr)}});
  manifest.write(out, true);
  fmt::print("{}: {} samples over {:.3g} s, ring visible in {}; wrote {}\n", s.name, rows.size(),
             times.empty() ? 0.0 : times.back() - times.front(), visible, (out / "labels.csv").string());
  return 0;
}
}  // namespace

void addTruthCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("truth", "Write the exact ring ground truth (labels.csv, optional label masks) of a scenario");
  auto a = std::make_shared<TruthArgs>();
  cmd->add_option("SCENARIO", a->scenario, "Scenario YAML")->required();
  cmd->add_option("-o,--out", a->out, "Output folder")->required();
  auto* times = cmd->add_option("--times", a->times, "START:STOP:STEP or t1,t2,... in seconds");
  cmd->add_option("--rate-hz", a->rate_hz, "Sample rate over the whole trajectory")->excludes(times);
  cmd->add_flag("--masks", a->masks, "Also write ring and marker label PNGs under masks/");
  cmd->add_option("--thickness-px", a->thickness_px, "Ring label thickness");
  cmd->callback([&action, a] { action = [a] { return runTruth(*a); }; });
}

}  // namespace leo::cli
