#include <fmt/format.h>

#include <memory>

#include "commands.h"
#include "leo/core/error.h"
#include "leo/sim/lighting_study.h"

namespace leo::cli {

void addStudyCommand(CLI::App& app, Action& action) {
  auto* study = app.add_subcommand("study", "Sweep a scenario over settings and tabulate what changes");
  study->require_subcommand(1);
  auto* cmd = study->add_subcommand("lighting", "Sun azimuth × elevation, Earthshine level, co-located light: APS RoI saturation, event rate, detection per setting");
  struct Args {
    std::string config, out;
    int threads = 0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("CONFIG", a->config, "Study YAML (configs/studies/)")->required();
  cmd->add_option("-o,--out", a->out, "Study folder (settings/, study.csv, plots/)")->required();
  cmd->add_option("--threads", a->threads, "Worker threads (default: all cores)");
  cmd->callback([&action, a] {
    action = [a] {
      if (a->threads < 0) throw InputError("--threads: expected an integer >= 0, got " + std::to_string(a->threads));
      const sim::LightingStudy s = sim::loadLightingStudy(a->config);
      const auto rows = sim::runLightingStudy(s, a->out, a->threads);
      auto opt = [](const std::optional<double>& v, const char* f) { return v ? fmt::format(fmt::runtime(f), *v) : std::string("-"); };
      fmt::print("{:<52} {:>10} {:>12} {:>10} {:>10}\n", "setting", "RoI sat %", "events/s", "found", "error px");
      for (const auto& r : rows)
        fmt::print("{:<52} {:>10} {:>12.4g} {:>10} {:>10}\n", r.setting.name, opt(r.roi_saturation_mean_percent, "{:.1f}"), r.event_rate_hz,
                   opt(r.detection_rate, "{:.2f}"), opt(r.centre_error_mean_px, "{:.2f}"));
      fmt::print("wrote {}/study.csv\n", a->out);
      return 0;
    };
  });
}

}  // namespace leo::cli
