#include <fmt/format.h>

#include <memory>

#include "commands.h"
#include "leo/core/output_folder.h"
#include "leo/core/error.h"
#include "leo/sim/studies/lighting_study.h"
#include "leo/sim/jobs/shard.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/studies/convergence_study.h"

namespace leo::cli {

namespace {

std::vector<int> parseSppList(const std::string& text) {
  std::vector<int> out;
  size_t pos = 0;
  while (pos <= text.size() && !text.empty()) {
    const size_t comma = text.find(',', pos);
    const std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || item.empty() || v < 1 || v > 1 << 20)
      throw InputError("--spp: expected a comma-separated list of sample counts in 1..1048576, got '" + text + "'");
    out.push_back(v);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

void addConvergenceCommand(CLI::App& study, Action& action) {
  auto* cmd =
      study.add_subcommand("convergence",
                           "Render one window at several qualities and a reference, sense each with the scenario's DVS, and tabulate "
                           "how far each one's events and sensor input are from the reference's");
  struct Args {
    std::string scenario, out, spp = "4,16,64", qualities;
    double start_s = sim::ConvergenceStudyOptions{}.start_s, end_s = sim::ConvergenceStudyOptions{}.end_s,
           rate_hz = sim::ConvergenceStudyOptions{}.rate_hz;
    int reference_spp = 256, threads = 0;
    bool reuse_frames = false, own_time_sampling = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("SCENARIO", a->scenario, "Scenario YAML")->required();
  cmd->add_option("-o,--out", a->out, "Study folder (convergence.csv, convergence.md, plots/, frames/ cache)")->required();
  cmd->add_option("--start-s", a->start_s, "Window start");
  cmd->add_option("--end-s", a->end_s, "Window end");
  cmd->add_option("--rate-hz", a->rate_hz, "Fixed render rate over the window");
  cmd->add_option("--spp", a->spp, "Fixed sample counts to compare, besides the scenario's own quality");
  cmd->add_option("--reference-spp", a->reference_spp, "Samples per pixel of the reference");
  cmd->add_option("--qualities", a->qualities, "YAML with `qualities: {NAME: {run keys}}` (and optionally `reference:`) instead of --spp");
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)");
  cmd->add_flag("--reuse-frames", a->reuse_frames, "Reuse frames cached in OUT/frames by another leosim build (same scenario and quality)");
  cmd->add_flag("--own-time-sampling", a->own_time_sampling,
                "Render each quality when its own time sampling says (fixed at its render_rate_hz, or adaptive as leosim run paces it); "
                "the reference stays at --rate-hz");
  cmd->callback([&action, a] {
    action = [a] {
      if (a->threads < 0) throw InputError("--threads: expected an integer >= 0, got " + std::to_string(a->threads));
      if (a->reference_spp < 1 || a->reference_spp > 1 << 20)
        throw InputError("--reference-spp: expected an integer in 1..1048576, got " + std::to_string(a->reference_spp));
      // Flags first, so a typo is reported before the scenario and its assets are loaded.
      const std::vector<int> fixed_spp = parseSppList(a->spp);
      sim::ConvergenceStudyOptions window;
      window.start_s = a->start_s, window.end_s = a->end_s, window.rate_hz = a->rate_hz;
      window.checkWindow();
      const sim::Scenario s = sim::loadScenario(a->scenario);
      sim::ConvergenceStudyOptions o = sim::defaultConvergenceStudy(s, fixed_spp, a->reference_spp);
      if (!a->qualities.empty()) sim::readQualitiesFile(a->qualities, s, o);
      o.start_s = a->start_s, o.end_s = a->end_s, o.rate_hz = a->rate_hz, o.threads = a->threads;
      o.reuse_frames_from_other_builds = a->reuse_frames;
      o.own_time_sampling = a->own_time_sampling;
      prepareOutputFolder(a->out);
      const auto rows = sim::runConvergenceStudy(s, o, a->out);
      fmt::print("{:<18} {:>8} {:>7} {:>9} {:>9} {:>10} {:>12} {:>7} {:>9} {:>10}\n", "quality", "events", "ON", "corr", "corr 4x4",
                 "4x4 10ms", "chg>thr/2", "frames", "mean spp", "s per s");
      for (const auto& r : rows)
        fmt::print("{:<18} {:>8} {:>7.3f} {:>9.3f} {:>9.3f} {:>10.3f} {:>12} {:>7} {:>9.1f} {:>10.1f}\n", r.name, r.events.events,
                   r.events.onShare(), r.count_correlation, r.count_correlation_4x4, r.count_correlation_4x4_10ms,
                   r.log_error_measured ? fmt::format("{:.2e}", r.log_error.change_over_limit) : "–", r.frames, r.mean_spp,
                   r.wallPerSimulated());
      fmt::print("wrote {}/convergence.md\n", a->out);
      return 0;
    };
  });
}

}  // namespace

void addStudyCommand(CLI::App& app, Action& action) {
  auto* study = app.add_subcommand("study", "Sweep a scenario over settings and tabulate what changes");
  study->require_subcommand(1);
  auto* cmd = study->add_subcommand(
      "lighting", "Sun azimuth × elevation, Earthshine level, co-located light: APS RoI saturation, event rate, detection per setting");
  struct Args {
    std::string config, out, shard = "0/1";
    int threads = 0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("CONFIG", a->config, "Study YAML (configs/studies/)")->required();
  cmd->add_option("-o,--out", a->out, "Study folder (settings/, study.csv, plots/)")->required();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)");
  cmd->add_option("--shard", a->shard, "i/n: run only settings k with k mod n = i (shards into one folder equal one study)");
  cmd->callback([&action, a] {
    action = [a] {
      if (a->threads < 0) throw InputError("--threads: expected an integer >= 0, got " + std::to_string(a->threads));
      const sim::Shard shard = sim::parseShard(a->shard);
      const sim::LightingStudy s = sim::loadLightingStudy(a->config);
      prepareOutputFolder(a->out);
      const sim::LightingStudyResult result = sim::runLightingStudy(s, a->out, a->threads, shard);
      if (!result.missing.empty()) {
        fmt::print(
            "{}: shard {}/{} ran {} setting(s); {} of {} not finished yet ({}{}); study.csv is written once every shard has finished\n",
            a->config, shard.index, shard.count, result.settings_run, result.missing.size(), s.settings.size(), result.missing.front(),
            result.missing.size() > 1 ? ", ..." : "");
        return 0;
      }
      const auto& rows = result.rows;
      auto opt = [](const std::optional<double>& v, const char* f) { return v ? fmt::format(fmt::runtime(f), *v) : std::string("-"); };
      fmt::print("{:<52} {:>10} {:>12} {:>10} {:>10}\n", "setting", "RoI sat %", "events/s", "found", "error px");
      for (const auto& r : rows)
        fmt::print("{:<52} {:>10} {:>12.4g} {:>10} {:>10}\n", r.setting.name, opt(r.roi_saturation_mean_percent, "{:.1f}"), r.event_rate_hz,
                   opt(r.detection_rate, "{:.2f}"), opt(r.centre_error_mean_px, "{:.2f}"));
      fmt::print("wrote {}/study.csv\n", a->out);
      return 0;
    };
  });
  addConvergenceCommand(*study, action);
}

}  // namespace leo::cli
