#include <fmt/format.h>

#include <memory>
#include <vector>

#include "commands.h"
#include "leo/core/error.h"
#include "leo/sim/robot/recorded_trajectory.h"
#include "leo/sim/run/expectations.h"
#include "leo/sim/run/run.h"
#include "leo/sim/run/run_figures.h"
#include "leo/sim/config/scenario.h"

namespace leo::cli {
namespace {

struct RunArgs {
  std::string scenario, out, expect, trajectory_from, joint_topic = leo::eventcam::kBagJointStatesTopic;
  int threads = 0;
  bool force = false, replace = false;
};

int runRun(const RunArgs& a) {
  sim::Scenario s = sim::loadScenario(a.scenario);
  if (!a.trajectory_from.empty()) sim::useRecordedTrajectory(s, a.trajectory_from, a.joint_topic);
  // Read before the run: a bad thresholds file fails then, not after it.
  const std::vector<sim::Expectation> expectations = a.expect.empty() ? std::vector<sim::Expectation>{} : sim::loadExpectations(a.expect);
  if (a.threads < 0) throw InputError("--threads: expected an integer >= 0 (0: all cores), got " + std::to_string(a.threads));
  sim::RunOptions o = s.run;
  o.threads = a.threads;
  o.force = a.force;
  o.replace_other_run = a.replace;
  const sim::RunSummary summary = sim::runScenario(s, o, a.out);
  const sim::RunFigures f = sim::runFigures(summary.json);
  fmt::print("{}: {} frames over {:.3g} s → {} events ({:.3g} Mev/s, {:.1f} % noise); render {:.1f} s, sensor {:.1f} s, detect {:.1f} s\n",
             s.name, f.frames, f.simulated_s, f.events, f.event_rate_hz * 1e-6, 100.0 * f.noise_fraction, f.render_s, f.sensor_s,
             f.detect_s);
  auto px = [](const std::optional<double>& v) { return v ? fmt::format("{:.2f}", *v) : std::string("-"); };
  if (const auto& d = f.detection)
    fmt::print(
        "  detection: {} windows, {} with the ring visible, the ring found in {}, {} false positives; centre error mean {} px, max {} px\n",
        d->windows, d->visible_windows, d->rate_visible ? fmt::format("{:.0f} %", 100.0 * *d->rate_visible) : std::string("-"),
        d->false_positives, px(d->centre_error_mean_px), px(d->centre_error_max_px));
  if (const auto& sat = f.saturation; sat && sat->roi_mean_percent)
    fmt::print("  APS: {} frames, mock-up saturated {:.1f} % on average (max {:.1f} %)\n", sat->frames, *sat->roi_mean_percent,
               *sat->roi_max_percent);
  fmt::print("  wrote {}\n", a.out);
  return a.expect.empty() ? 0 : reportExpectations(summary.json, expectations, a.expect);
}

}  // namespace

void addRunCommand(CLI::App& app, Action& action) {
  auto* cmd =
      app.add_subcommand("run", "Run a scenario end to end: trajectory, photometric frames, DVS events and ground truth, into one folder");
  auto a = std::make_shared<RunArgs>();
  cmd->add_option("SCENARIO", a->scenario, "Scenario YAML")->required();
  cmd->add_option("-o,--out", a->out, "Run folder")->required();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)");
  cmd->add_flag("--force", a->force, "Run even past the size bound (100,000 rendered frames)");
  cmd->add_flag("--replace", a->replace, "Remove a run of other settings in OUT (finished or not) and run this one");
  cmd->add_option("--trajectory-from", a->trajectory_from,
                  "A ROS bag whose joint states (sensor_msgs/JointState, the UR driver's names) become the trajectory: each a waypoint "
                  "at its stamp, counted from the first");
  cmd->add_option("--joint-topic", a->joint_topic, "The bag's topic of joint states");
  cmd->add_option("--expect", a->expect, "YAML regression thresholds on summary.json keys; exit 3 when one is not met");
  cmd->callback([&action, a] { action = [a] { return runRun(*a); }; });
}

}  // namespace leo::cli
