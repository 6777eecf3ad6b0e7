#include <fmt/format.h>

#include <memory>

#include "commands.h"
#include "leo/core/atomic_file.h"
#include "leo/core/error.h"
#include "leo/detect/detections_csv.h"
#include "leo/eventcam/io/event_files.h"
#include "leo/sim/evaluation.h"
#include "leo/sim/scenario.h"

namespace leo::cli {

void addDetectCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("detect", "Detect the docking ring in an event file: histogram → CNN → skeleton → RANSAC ellipse → pose");
  struct Args {
    std::string events, model, scenario, out;
    int window_events = 0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--events", a->events, "Event file (.h5, .txt, .npy)")->required();
  cmd->add_option("--scenario", a->scenario, "Scenario or bench YAML: the camera, the ring radius and the detector settings")->required();
  cmd->add_option("--model", a->model, "Ring-filter model (default: the scenario's detect.model)");
  cmd->add_option("--window-events", a->window_events, "Events per window (default: the scenario's, 20000)");
  cmd->add_option("-o,--out", a->out, "detections.csv")->required();
  cmd->callback([&action, a] {
    action = [a] {
      const sim::Scenario s = sim::loadScenario(a->scenario);
      detect::DetectionOptions o = s.detection;
      if (a->window_events != 0) {
        o.window.events_per_window = a->window_events;
        try {
          o.window.check();
        } catch (const OptionError& e) {
          throw InputError("--window-events: expected " + e.expected() + ", got " + e.got());
        }
      }
      if (a->model.empty() && !s.model) throw InputError("--model: no model given and " + a->scenario + " names none (detect.model)");
      const detect::RingFilter filter = detect::RingFilter::load(a->model.empty() ? *s.model : std::filesystem::path(a->model));
      const eventcam::EventStream events = eventcam::readEvents(a->events);
      const render::CameraModel camera(s.bench.camera);
      const auto detections = detect::DetectionPipeline(filter, camera, o).run(events);
      detect::writeDetectionsCsv(a->out, detections);
      std::size_t found = 0;
      double total_ms = 0.0;
      for (const auto& d : detections) found += d.found, total_ms += d.timing.total_ms;
      fmt::print("{}: {} windows, ring found in {}; {:.2f} ms per window; wrote {}\n", a->events, detections.size(), found,
                 detections.empty() ? 0.0 : total_ms / static_cast<double>(detections.size()), a->out);
      return 0;
    };
  });
}

void addEvalCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("eval", "Score detections against ground truth: centre errors (both definitions), detection and false-positive rates, pose errors");
  struct Args {
    std::string detections, labels, out;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--detections", a->detections, "detections.csv")->required();
  cmd->add_option("--labels", a->labels, "labels.csv")->required();
  cmd->add_option("-o,--out", a->out, "Folder for evaluation.json and centre_error.png")->required();
  cmd->callback([&action, a] {
    action = [a] {
      const sim::Evaluation ev = sim::evaluateDetections(detect::readDetectionsCsv(a->detections), sim::readLabelsCsv(a->labels));
      const std::filesystem::path out(a->out);
      writeFileAtomically(out / "evaluation.json", ev.json().dump(2) + "\n");
      sim::plotCentreErrors(out / "centre_error.png", ev);
      fmt::print("{}\n", ev.json().dump(2));
      return 0;
    };
  });
}

}  // namespace leo::cli
