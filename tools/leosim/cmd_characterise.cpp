#include <fmt/format.h>

#include <memory>

#include "commands.h"
#include "leo/core/error.h"
#include "leo/core/output_folder.h"
#include "leo/core/progress.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/studies/sensor_characterisation.h"

namespace leo::cli {

void addCharacteriseCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("characterise",
                                 "Measure a sensor file's DVS as a lab characterises a camera: background activity, step latency and "
                                 "jitter, photoreceptor bandwidth over five decades of light, and the S-curve, beside the camera's "
                                 "published measurements");
  struct Args {
    std::string sensor, out, published;
    double still_s = sim::SensorCharacterisationOptions{}.still_s;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("SENSOR", a->sensor, "Sensor (or scenario) YAML (configs/sensors/davis346.yaml)")->required();
  cmd->add_option("-o,--out", a->out, "Output folder: characterisation.csv, s_curve.csv, plots")->required();
  cmd->add_option("--published", a->published,
                  "CSV of the real camera's measurements to draw beside (configs/sensors/davis346_measured.csv)");
  cmd->add_option("--still-s", a->still_s, "Seconds of still light per illuminance (64 × 64 pixels)")->always_capture_default();
  cmd->callback([&action, a] {
    action = [a] {
      if (!(a->still_s > 0.0)) throw InputError(fmt::format("--still-s: expected a number > 0, got {}", a->still_s));
      const sim::Scenario s = sim::loadScenario(a->sensor);
      const std::vector<sim::PublishedPoint> published =
          a->published.empty() ? std::vector<sim::PublishedPoint>{} : sim::readPublishedPoints(a->published);
      prepareOutputFolder(a->out);
      sim::SensorCharacterisationOptions o;
      o.still_s = a->still_s;
      Progress progress("characterise", o.illuminances_lux.size(), "illuminances");
      const sim::SensorCharacterisation c = sim::characteriseSensor(s.dvs, o, [&progress](int, int) { progress.advance(); });
      progress.finish();
      sim::writeSensorCharacterisation(a->out, c, published);
      fmt::print("{:>12} {:>12} {:>12} {:>10} {:>12} {:>12} {:>12}\n", "lux", "BA (Hz/px)", "model", "ON share", "latency ms", "jitter ms",
                 "cutoff Hz");
      for (const auto& r : c.rows)
        fmt::print("{:>12g} {:>12.4g} {:>12.4g} {:>10.3f} {:>12.4g} {:>12.4g} {:>12.4g}\n", r.illuminance_lux, r.background_hz,
                   r.background_model_hz, r.on_share, 1e3 * r.latency_median_s, 1e3 * r.jitter_s, r.bandwidth_hz);
      fmt::print("wrote {}\n", a->out);
      return 0;
    };
  });
}

}  // namespace leo::cli
