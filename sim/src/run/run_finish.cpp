// `leosim run` after the simulation: the segments assembled into the run's files, detection scored
// against the ground truth, and the summary.
#include <fmt/format.h>

#include <algorithm>

#include "leo/core/time.h"
#include "leo/detect/detections_csv.h"
#include "leo/eventcam/io/event_files.h"
#include "leo/eventcam/io/frame_sequence.h"
#include "leo/sim/run/render_quality.h"
#include "leo/sim/run/run_bag.h"
#include "leo/sim/run/run_plots.h"
#include "run_steps.h"

namespace leo::sim::run_steps {
namespace fs = std::filesystem;

long RunRecord::frames() const {
  long n = 0;
  for (const auto& [why, count] : frames_by_reason) n += count;
  return n;
}

RunRecord assembleSegments(const RunCheckpoint& checkpoint, int segments) {
  RunRecord record;
  for (int seg = 0; seg < segments; ++seg) {
    RunSegment part = checkpoint.readSegment(seg);
    record.events.insert(record.events.end(), part.events.begin(), part.events.end());
    record.labels.insert(record.labels.end(), part.labels.begin(), part.labels.end());
    record.saturation.insert(record.saturation.end(), part.saturation.begin(), part.saturation.end());
    record.render_s += part.info.value("render_s", 0.0);
    record.sensor_s += part.info.value("sensor_s", 0.0);
    record.mean_spp_sum += part.info.value("mean_spp_sum", 0.0);
    for (const auto& [why, n] : part.info["frames_by_reason"].items()) record.frames_by_reason[why] += n.get<long>();
  }
  return record;
}

nlohmann::json writeRunFiles(const Scenario& s, const RunOptions& o, const fs::path& out, const RunRecord& record,
                             const render::CameraModel& camera, bool aps) {
  const eventcam::EventFileInfo size{camera.width(), camera.height()};
  nlohmann::json outputs = {{"events", {"events.h5"}}, {"labels", "labels.csv"}, {"summary", "summary.json"}};
  eventcam::writeEvents(out / "events.h5", record.events, size);
  writeLabelsCsv(out / "labels.csv", record.labels);
  for (const auto& format : o.event_formats) {
    // The bag is the bench's recording: events with the APS frames, calibration, joints, transforms
    // and ground truth; the other formats hold the events alone.
    if (format == "bag")
      writeRunBag(out / "events.bag", s, o.bag_frames, record.events, record.labels, aps ? record.saturation : std::vector<SaturationRow>{},
                  out / "aps", camera);
    else
      eventcam::writeEvents(out / ("events." + format), record.events, size);
    outputs["events"].push_back("events." + format);
  }
  if (aps) {
    writeSaturationCsv(out / "saturation.csv", record.saturation);
    plotSaturation(out / "plots" / "saturation.png", record.saturation);
    outputs["aps"] = "aps/";
    outputs["saturation"] = "saturation.csv";
  }
  if (o.write_frames) {
    // The index `leosim events --frames` reads: a run's frames are a frame source as they stand.
    std::vector<eventcam::FrameEntry> index;
    for (size_t k = 0; k < record.labels.size(); ++k) index.push_back({fmt::format("{:06d}.exr", k), record.labels[k].t_s});
    eventcam::writeFrameIndex(out / "frames", index);
  }
  return outputs;
}

DetectionOutcome detectAndScore(const Scenario& s, const detect::RingFilter& filter, const render::CameraModel& camera,
                                const RunRecord& record, const fs::path& out, nlohmann::json& outputs) {
  DetectionOutcome outcome;
  const auto d0 = Clock::now();
  outcome.detections = detect::DetectionPipeline(filter, camera, s.detection).run(record.events);
  outcome.detect_s = seconds(Clock::now() - d0);
  detect::writeDetectionsCsv(out / "detections.csv", outcome.detections);
  detect::writeDetectionTimingCsv(out / "detections_timing.csv", outcome.detections);
  EvaluationOptions scoring;
  scoring.roll_symmetry_deg = s.detection.markers.symmetryDeg();
  outcome.evaluation = evaluateDetections(outcome.detections, record.labels, scoring);
  plotCentreErrors(out / "plots" / "centre_error.png", *outcome.evaluation);
  outputs["detections"] = "detections.csv";
  outputs["detection_timing"] = "detections_timing.csv";
  return outcome;
}

void writeRunPlots(const Scenario& s, const RunOptions& o, const fs::path& out, const RunRecord& record, const render::CameraModel& camera,
                   bool aps, const DetectionOutcome& detection, nlohmann::json& outputs) {
  const Evaluation* evaluation = detection.evaluation ? &*detection.evaluation : nullptr;
  if (aps) plotDetectionAndSaturation(out / "plots" / "detection.png", evaluation, record.saturation);
  if (o.write_animation && writeEventAnimation(out / "plots" / "event_frames.avi", record.events, camera.width(), camera.height(),
                                               s.model ? &detection.detections : nullptr, record.labels, AnimationOptions{}))
    outputs["animation"] = "plots/event_frames.avi";
  outputs["plots"] = "plots/";
  if (o.write_frames) outputs["frames"] = "frames/";
}

namespace {

nlohmann::json eventsJson(const eventcam::EventStream& events, double span_s) {
  std::size_t on = 0, noise = 0;
  for (const auto& e : events) {
    on += e.polarity > 0;
    noise += e.label != eventcam::EventLabel::kSignal;
  }
  const auto n = static_cast<double>(events.size());
  return {{"count", events.size()},
          {"rate_hz", span_s > 0 ? n / span_s : 0.0},
          {"on_fraction", events.empty() ? 0.0 : static_cast<double>(on) / n},
          {"noise_fraction", events.empty() ? 0.0 : static_cast<double>(noise) / n}};
}

nlohmann::json saturationSummaryJson(const std::vector<SaturationRow>& rows, std::optional<double> SaturationRow::*column) {
  const auto summary = summariseSaturation(rows, column);
  return summary ? nlohmann::json{{"mean", summary->mean_percent}, {"max", summary->max_percent}} : nlohmann::json(nullptr);
}

nlohmann::json saturationJson(const Scenario& s, const std::vector<SaturationRow>& saturation) {
  double whole = 0.0;
  for (const auto& r : saturation) whole += r.saturated_percent;
  return {{"frames", saturation.size()},
          {"rgb_roi_percent", saturationSummaryJson(saturation, &SaturationRow::roi_saturated_percent)},
          {"rgb_ring_percent", saturationSummaryJson(saturation, &SaturationRow::ring_saturated_percent)},
          {"whole_frame_percent_mean", saturation.empty() ? 0.0 : whole / static_cast<double>(saturation.size())},
          {"exposure_s", s.aps.exposure_s},
          {"colour", s.aps.colour}};
}

nlohmann::json renderJson(const RunOptions& o, const RunRecord& record) {
  const long frames = record.frames();
  const auto& sampling = o.sampling;
  const std::string why = sampling.adaptive
                              ? fmt::format(
                                    "adaptive: next frame when the predicted log change reaches {} (quantile {} of pixels), "
                                    "between {} and {} frames/s; plus every APS sub-frame and checkpoint",
                                    sampling.max_log_change, sampling.quantile, sampling.min_rate_hz, sampling.max_rate_hz)
                              : fmt::format("fixed rate {} frames/s, plus every APS sub-frame and checkpoint", sampling.rate_hz);
  return {{"frames", frames},
          {"frames_by_reason", record.frames_by_reason},
          {"time_sampling", sampling.adaptive ? "adaptive" : "fixed"},
          {"samples_per_pixel", o.samples_per_pixel},
          {"quality", renderQualityJson(o)},
          {"samples_per_pixel_mean", frames > 0 ? record.mean_spp_sum / static_cast<double>(frames) : 0.0},
          {"why", why}};
}

}  // namespace

nlohmann::json summaryJson(const Scenario& s, const RunOptions& o, const RunPlan& plan, const RunRecord& record, bool aps,
                           const DetectionOutcome& detection, double total_s, int resumed) {
  const double span = nsToSeconds(plan.end_ns - plan.start_ns);
  return {{"scenario", s.name},
          {"simulated_s", span},
          {"events", eventsJson(record.events, span)},
          {"render", renderJson(o, record)},
          {"detection", detection.evaluation ? detection.evaluation->json() : nlohmann::json(nullptr)},
          {"saturation", aps ? saturationJson(s, record.saturation) : nlohmann::json(nullptr)},
          {"timing",
           {{"render_s", record.render_s},
            {"sensor_s", record.sensor_s},
            {"detect_s", detection.detect_s},
            {"total_s", total_s},
            {"resumed_after_segments", resumed}}}};
}

}  // namespace leo::sim::run_steps
