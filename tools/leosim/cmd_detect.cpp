#include <fmt/format.h>

#include <fstream>
#include <memory>

#include "commands.h"
#include "leo/sim/truth/recorded_truth.h"
#include "leo/core/output_folder.h"
#include "leo/sim/run/expectations.h"
#include "leo/core/atomic_file.h"
#include "leo/core/error.h"
#include "leo/detect/background_activity_filter.h"
#include "leo/detect/detections_csv.h"
#include "leo/detect/trace_image.h"
#include "leo/eventcam/io/event_files.h"
#include "leo/sim/truth/evaluation.h"
#include "leo/sim/config/scenario.h"

namespace leo::cli {
namespace {

// What the background-activity filter kept, by the emulator's labels where the file has them (a
// recording's events are all "signal").
std::string describeFiltering(const detect::BackgroundActivityFilterCounts& c) {
  std::int64_t in = 0, out = 0;
  for (int k = 0; k < c.kLabels; ++k) in += c.in[k], out += c.out[k];
  std::string line = fmt::format("background-activity filter: {} of {} events passed", out, in);
  if (c.in[0] == in) return line;
  static constexpr const char* kNames[] = {"signal", "leak", "shot", "hot"};
  for (int k = 0; k < c.kLabels; ++k)
    if (c.in[k] > 0) line += fmt::format(", {} {:.1f} %", kNames[k], 100.0 * static_cast<double>(c.out[k]) / static_cast<double>(c.in[k]));
  return line;
}

}  // namespace

void addDetectCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("detect", "Detect the docking ring in an event file: histogram → CNN → skeleton → RANSAC ellipse → pose");
  struct Args {
    std::string events, model, scenario, out, trace_dir, labels, topic = eventcam::kBagEventTopic;
    int window_events = 0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--events", a->events, "Event file (.h5, .txt, .npy, .aedat4, .bag)")->required();
  cmd->add_option("--topic", a->topic, "A .bag's topic of dvs_msgs/EventArray events");
  cmd->add_option("--scenario", a->scenario, "Scenario or bench YAML: the camera, the ring radius and the detector settings")->required();
  cmd->add_option("--model", a->model, "Ring-filter model (default: the scenario's detect.model)");
  cmd->add_option("--window-events", a->window_events, "Events per window (0: the scenario's detect.window_events)");
  cmd->add_option("-o,--out", a->out, "detections.csv")->required();
  cmd->add_option(
      "--trace-dir", a->trace_dir,
      "Folder for one PNG per window: histogram | filter output | skeleton, inliers and ellipse (| the marker map, for a model with a marker head)");
  cmd->add_option("--labels", a->labels, "labels.csv of the run the events came from: the true ellipse is drawn in the traces");
  cmd->callback([&action, a] {
    action = [a] {
      if (!a->labels.empty() && a->trace_dir.empty()) throw InputError("--labels: only used with --trace-dir");
      if (a->topic != eventcam::kBagEventTopic && eventcam::eventFormatForPath(a->events) != eventcam::EventFormat::kRosBag)
        throw InputError("--topic " + a->topic + ": only a .bag event file has topics, got " + a->events);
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
      const eventcam::EventStream events = eventcam::readEvents(a->events, nullptr, a->topic);
      const render::CameraModel camera(s.bench.camera);
      for (size_t i = 0; i < events.size(); ++i)
        if (events[i].x >= camera.width() || events[i].y >= camera.height())
          throw InputError(fmt::format("{}: event {} at ({}, {}) lies outside the {} x {} sensor of {}", a->events, i + 1, events[i].x,
                                       events[i].y, camera.width(), camera.height(), a->scenario));
      prepareOutputFile(a->out);
      if (!a->trace_dir.empty()) prepareOutputFolder(a->trace_dir, "--trace-dir");
      const std::vector<sim::LabelRow> labels = a->labels.empty() ? std::vector<sim::LabelRow>{} : sim::readLabelsCsv(a->labels);
      std::vector<detect::DetectionTrace> traces;
      detect::BackgroundActivityFilterCounts filtered;
      const auto detections = detect::DetectionPipeline(filter, camera, o).run(events, a->trace_dir.empty() ? nullptr : &traces, &filtered);
      detect::writeDetectionsCsv(a->out, detections);
      detect::writeDetectionTimingCsv(detect::detectionTimingPathFor(a->out), detections);
      for (size_t i = 0; i < traces.size(); ++i) {
        std::optional<detect::Ellipse> truth;
        if (!labels.empty()) {
          const sim::RingTruth& g = sim::nearestLabel(labels, sim::windowMidS(detections[i].window)).truth;
          if (g.visible && g.ellipse_valid) truth = g.ellipse;
        }
        detect::writeTraceImage(std::filesystem::path(a->trace_dir) / fmt::format("window_{:05d}.png", i), traces[i], detections[i], truth);
      }
      if (o.noise_filter.enabled) fmt::print("{}\n", describeFiltering(filtered));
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
  auto* cmd = app.add_subcommand(
      "eval",
      "Score detections against ground truth (centre errors by both definitions, detection and false-positive rates, pose "
      "errors), or check a run's summary.json against regression thresholds (--expect; exit 3 when one fails)");
  struct Args {
    std::string detections, labels, summary, out, expect, bag, scenario, truth_from = "joint_states";
    sim::EvaluationOptions scoring;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--detections", a->detections, "detections.csv");
  cmd->add_option("--min-ellipse-iou", a->scoring.min_ellipse_iou,
                  "A detection is the ring when its ellipse and the true one overlap by at least this intersection over union");
  cmd->add_option("--labels", a->labels, "labels.csv");
  cmd->add_option("--bag", a->bag, "A bench recording whose robot poses give the truth (instead of --labels), with --scenario");
  cmd->add_option("--scenario", a->scenario, "With --bag: the bench (hand-eye transform, mock-up mount, port) the recording was made on");
  cmd->add_option("--truth-from", a->truth_from, "With --bag: joint_states (the UR5e's kinematics) or tf (the /tf chain base -> tool0)");
  cmd->add_option("--summary", a->summary, "A run's summary.json, instead of --detections and --labels");
  cmd->add_option("-o,--out", a->out, "Folder for evaluation.json and centre_error.png");
  cmd->add_option("--expect", a->expect, "YAML thresholds on summary keys (expect: {key: {min, max}})");
  cmd->callback([&action, a] {
    action = [a] {
      a->scoring.check();
      const std::vector<sim::Expectation> expectations =
          a->expect.empty() ? std::vector<sim::Expectation>{} : sim::loadExpectations(a->expect);
      nlohmann::json doc;
      if (!a->summary.empty()) {
        if (!a->detections.empty() || !a->labels.empty())
          throw InputError("--summary: give either --summary or --detections with --labels, not both");
        if (a->expect.empty()) throw InputError("--summary: needs --expect (there is nothing to compute from a summary alone)");
        std::ifstream in(a->summary);
        if (!in) throw InputError(a->summary + ": cannot open summary");
        doc = nlohmann::json::parse(in, nullptr, false);
        if (doc.is_discarded() || !doc.is_object()) throw InputError(a->summary + ": not a JSON summary");
      } else {
        if (!a->bag.empty() && !a->labels.empty()) throw InputError("--bag: give either --bag (with --scenario) or --labels, not both");
        if (!a->bag.empty() && a->scenario.empty()) throw InputError("--bag: needs --scenario (the bench the recording was made on)");
        if (a->truth_from != "joint_states" && a->truth_from != "tf")
          throw InputError("--truth-from: expected joint_states or tf, got '" + a->truth_from + "'");
        if (a->detections.empty() || (a->labels.empty() && a->bag.empty()))
          throw InputError("--detections and --labels (or --bag with --scenario): both needed (or --summary with --expect)");
        const std::vector<sim::LabelRow> labels =
            a->bag.empty()
                ? sim::readLabelsCsv(a->labels)
                : sim::truthFromBag(a->bag, sim::loadScenario(a->scenario),
                                    a->truth_from == "tf" ? sim::RecordedTruthSource::kTf : sim::RecordedTruthSource::kJointStates);
        if (labels.empty()) throw InputError((a->bag.empty() ? a->labels : a->bag) + ": no ground-truth rows to evaluate against");
        const sim::Evaluation ev = sim::evaluateDetections(detect::readDetectionsCsv(a->detections), labels, a->scoring);
        if (!a->out.empty()) prepareOutputFolder(a->out);
        doc = {{"detection", ev.json()}};
        if (!a->out.empty()) {
          const std::filesystem::path out(a->out);
          writeFileAtomically(out / "evaluation.json", ev.json().dump(2) + "\n");
          if (!a->bag.empty()) sim::writeLabelsCsv(out / "labels.csv", labels);  // the truth the bag implied
          sim::plotCentreErrors(out / "centre_error.png", ev);
        }
        if (a->expect.empty()) fmt::print("{}\n", ev.json().dump(2));
      }
      return a->expect.empty() ? 0 : reportExpectations(doc, expectations, a->expect);
    };
  });
}

int reportExpectations(const nlohmann::json& summary, const std::vector<sim::Expectation>& expectations, const std::string& expect_file) {
  const auto results = sim::checkExpectations(summary, expectations);
  int failed = 0;
  for (const auto& r : results) {
    fmt::print("{}\n", r.describe());
    failed += r.passed ? 0 : 1;
  }
  fmt::print("{}: {} of {} expectations met\n", expect_file, results.size() - static_cast<size_t>(failed), results.size());
  return failed ? sim::kExpectationFailedExit : 0;
}

}  // namespace leo::cli
