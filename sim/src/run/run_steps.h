#pragma once
// The steps of `leosim run` (run.cpp puts them in order): schedule the frames, simulate them segment by
// segment (render → sensor chain → ground truth, checkpointed), then assemble the segments, write the
// run's files, detect and score, and summarise. Private to sim.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "leo/detect/pipeline.h"
#include "leo/detect/ring_filter.h"
#include "leo/eventcam/event.h"
#include "leo/render/camera_model.h"
#include "leo/sim/truth/evaluation.h"
#include "leo/sim/truth/labels_csv.h"
#include "leo/sim/run/render_schedule.h"
#include "leo/sim/run/run_checkpoint.h"
#include "leo/sim/run/run_options.h"
#include "leo/sim/run/saturation_csv.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/run/sensor_chain.h"

namespace leo::sim::run_steps {

using Clock = std::chrono::steady_clock;
inline double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// The simulated interval and the times the frames must include.
struct RunPlan {
  std::int64_t start_ns = 0, end_ns = 0;
  std::vector<std::int64_t> segment_ends_ns;  // the last is end_ns
  RenderSchedule schedule;
};
RunPlan planRun(const RunOptions& o, const eventcam::ApsRecorder* aps, std::int64_t start_ns, std::int64_t end_ns);

// Renders and senses every segment not yet in the checkpoint, resuming after the last finished one;
// each segment's events, labels, saturation rows and timings go into the checkpoint. Returns how
// many segments were finished before this call.
int simulateSegments(const Scenario& s, const RunOptions& o, const std::filesystem::path& out, const RunPlan& plan,
                     const RunCheckpoint& checkpoint, SensorChain& sensor);

// Every segment's results, in order, with their timings summed.
struct RunRecord {
  eventcam::EventStream events;
  std::vector<LabelRow> labels;
  std::vector<SaturationRow> saturation;
  double render_s = 0.0, sensor_s = 0.0, mean_spp_sum = 0.0;
  RenderReasonCounts frames_by_reason;
  long frames() const;
};
RunRecord assembleSegments(const RunCheckpoint& checkpoint, int segments);

// The event files, labels, saturation and frame index; returns the manifest's `outputs`.
nlohmann::json writeRunFiles(const Scenario& s, const RunOptions& o, const std::filesystem::path& out, const RunRecord& record,
                             const render::CameraModel& camera, bool aps);

// Detection on the events, scored against the labels, with its files and plots (into outputs).
struct DetectionOutcome {
  std::vector<detect::WindowDetection> detections;
  std::optional<Evaluation> evaluation;
  double detect_s = 0.0;
};
DetectionOutcome detectAndScore(const Scenario& s, const detect::RingFilter& filter, const render::CameraModel& camera,
                                const RunRecord& record, const std::filesystem::path& out, nlohmann::json& outputs);
// The plots that need detection and saturation together, and the event animation.
void writeRunPlots(const Scenario& s, const RunOptions& o, const std::filesystem::path& out, const RunRecord& record,
                   const render::CameraModel& camera, bool aps, const DetectionOutcome& detection, nlohmann::json& outputs);

// summary.json's document.
nlohmann::json summaryJson(const Scenario& s, const RunOptions& o, const RunPlan& plan, const RunRecord& record, bool aps,
                           const DetectionOutcome& detection, double total_s, int resumed);

}  // namespace leo::sim::run_steps
