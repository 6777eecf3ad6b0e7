#include "leo/sim/run.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "leo/core/atomic_file.h"
#include "leo/core/error.h"
#include "leo/core/progress.h"
#include "leo/eventcam/io/event_files.h"
#include "leo/render/path_tracer.h"
#include "leo/detect/detections_csv.h"
#include "leo/sim/evaluation.h"
#include "leo/sim/labels_csv.h"
#include "leo/sim/run_manifest.h"

namespace leo::sim {
namespace fs = std::filesystem;

void RunOptions::check() const {
  if (!(render_rate_hz > 0.0 && render_rate_hz <= 1e6)) throw OptionError("render_rate_hz", "a number in (0, 1e6]", fmt::format("{}", render_rate_hz));
  if (samples_per_pixel < 1) throw OptionError("samples_per_pixel", "an integer >= 1", std::to_string(samples_per_pixel));
  if (max_depth < 1) throw OptionError("max_depth", "an integer >= 1", std::to_string(max_depth));
  if (end_s >= 0.0 && !(end_s > start_s)) throw OptionError("end_s", fmt::format("a time after start_s = {}", start_s), fmt::format("{}", end_s));
}

RunSummary runScenario(const Scenario& s, const RunOptions& o, const fs::path& out) {
  o.check();
  using Clock = std::chrono::steady_clock;
  const auto t_begin = Clock::now();
  RunManifest manifest("run", s.source_file, s.resolved.get(), s.seed);
  manifest.set("run_options", {{"start_s", o.start_s}, {"end_s", o.end_s}, {"render_rate_hz", o.render_rate_hz},
                               {"samples_per_pixel", o.samples_per_pixel}, {"max_depth", o.max_depth}});
  manifest.write(out, false);

  const double end = o.end_s >= 0.0 ? o.end_s : s.endTime();
  const auto frames = static_cast<long>(std::floor((end - o.start_s) * o.render_rate_hz + 1e-9)) + 1;
  const render::Scene scene(buildBenchScene(s.bench, s.lighting, s.look));
  const render::CameraModel camera(s.bench.camera);
  render::RenderOptions ro;
  ro.samples_per_pixel = o.samples_per_pixel;
  ro.max_depth = o.max_depth;
  ro.seed = s.seed;
  ro.threads = o.threads;
  eventcam::DvsOptions dvs_options = s.dvs;
  dvs_options.threads = o.threads;
  eventcam::DvsEmulator dvs(dvs_options);
  const std::vector<float> cosines = eventcam::chiefRayCosines(camera.width(), camera.height(), camera.fx(), camera.principalPoint().x(),
                                                               camera.principalPoint().y());
  std::vector<LabelRow> labels;
  eventcam::EventStream events;
  double render_s = 0.0, sensor_s = 0.0;
  Progress progress("run " + s.name, static_cast<std::uint64_t>(frames), "frames");
  for (long i = 0; i < frames; ++i) {
    const double t = o.start_s + static_cast<double>(i) / o.render_rate_hz;
    const auto r0 = Clock::now();
    const auto instant = scene.at({{"mockup", s.worldFromMockupAt(t)}});
    const render::Frame frame = render::renderFrame(*instant, camera, s.bench.world_from_cam, ro);
    const auto r1 = Clock::now();
    if (o.write_frames) {
      render::writeFrameExr((out / "frames" / fmt::format("{:06d}.exr", i)).string(), frame);
    }
    std::vector<float> lux = frame.luminance;
    eventcam::applyOptics(lux, cosines, s.optics);
    dvs.addFrame(lux, std::llround(t * 1e9));
    const eventcam::EventStream batch = dvs.takeEvents();
    events.insert(events.end(), batch.begin(), batch.end());
    const auto r2 = Clock::now();
    render_s += std::chrono::duration<double>(r1 - r0).count();
    sensor_s += std::chrono::duration<double>(r2 - r1).count();
    labels.push_back({t, computeRingTruth(camera, s.camFromRingAt(t), s.bench.port)});
    progress.advance();
  }
  progress.finish();
  eventcam::writeEvents(out / "events.h5", events, {camera.width(), camera.height()});
  writeLabelsCsv(out / "labels.csv", labels);

  // Detection on the event stream, scored against the ground truth at each window's mid time.
  nlohmann::json detection = nullptr;
  double detect_s = 0.0;
  if (s.model) {
    const auto d0 = Clock::now();
    const detect::RingFilter filter = detect::RingFilter::load(*s.model);
    const auto detections = detect::DetectionPipeline(filter, camera, s.detection).run(events);
    detect_s = std::chrono::duration<double>(Clock::now() - d0).count();
    detect::writeDetectionsCsv(out / "detections.csv", detections);
    const Evaluation ev = evaluateDetections(detections, labels);
    plotCentreErrors(out / "plots" / "centre_error.png", ev);
    detection = ev.json();
  }

  std::size_t on = 0, noise = 0;
  for (const auto& e : events) {
    on += e.polarity > 0;
    noise += e.label != eventcam::EventLabel::kSignal;
  }
  const double span = end - o.start_s;
  RunSummary summary;
  summary.json = {
      {"scenario", s.name},
      {"events", {{"count", events.size()}, {"rate_hz", span > 0 ? static_cast<double>(events.size()) / span : 0.0},
                  {"on_fraction", events.empty() ? 0.0 : static_cast<double>(on) / static_cast<double>(events.size())},
                  {"noise_fraction", events.empty() ? 0.0 : static_cast<double>(noise) / static_cast<double>(events.size())}}},
      {"render", {{"frames", frames}, {"rate_hz", o.render_rate_hz}, {"samples_per_pixel", o.samples_per_pixel},
                  {"why", "fixed rate: the adaptive sampler is not built yet"}}},
      {"simulated_s", span},
      {"detection", detection},
      {"timing", {{"render_s", render_s}, {"sensor_s", sensor_s}, {"detect_s", detect_s},
                  {"total_s", std::chrono::duration<double>(Clock::now() - t_begin).count()}}}};
  writeFileAtomically(out / "summary.json", summary.json.dump(2) + "\n");
  manifest.set("outputs", {{"events", "events.h5"}, {"labels", "labels.csv"}, {"summary", "summary.json"},
                           {"detections", s.model ? nlohmann::json("detections.csv") : nlohmann::json(nullptr)},
                           {"frames", o.write_frames ? nlohmann::json("frames/") : nlohmann::json(nullptr)}});
  manifest.write(out, true);
  return summary;
}

}  // namespace leo::sim
