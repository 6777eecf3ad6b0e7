#include <fmt/format.h>

#include <memory>

#include "commands.h"
#include "leo/core/error.h"
#include "leo/sim/run.h"
#include "leo/sim/scenario.h"

namespace leo::cli {
namespace {

struct RunArgs {
  std::string scenario, out;
  int threads = 0;
};

int runRun(const RunArgs& a) {
  const sim::Scenario s = sim::loadScenario(a.scenario);
  if (a.threads < 0) throw InputError("--threads: expected an integer >= 0 (0: all cores), got " + std::to_string(a.threads));
  sim::RunOptions o = s.run;
  o.threads = a.threads;
  const sim::RunSummary summary = sim::runScenario(s, o, a.out);
  const auto& j = summary.json;
  fmt::print("{}: {} frames over {:.3g} s → {} events ({:.3g} Mev/s, {:.1f} % noise); render {:.1f} s, sensor {:.1f} s; wrote {}\n", s.name,
             j["render"]["frames"].get<long>(), j["simulated_s"].get<double>(), j["events"]["count"].get<std::size_t>(),
             j["events"]["rate_hz"].get<double>() * 1e-6, 100.0 * j["events"]["noise_fraction"].get<double>(), j["timing"]["render_s"].get<double>(),
             j["timing"]["sensor_s"].get<double>(), a.out);
  return 0;
}

}  // namespace

void addRunCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("run", "Run a scenario end to end: trajectory, photometric frames, DVS events and ground truth, into one folder");
  auto a = std::make_shared<RunArgs>();
  cmd->add_option("SCENARIO", a->scenario, "Scenario YAML")->required();
  cmd->add_option("-o,--out", a->out, "Run folder")->required();
  cmd->add_option("--threads", a->threads, "Worker threads (default: all cores)");
  cmd->callback([&action, a] { action = [a] { return runRun(*a); }; });
}

}  // namespace leo::cli
