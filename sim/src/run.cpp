#include "leo/sim/run.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <fstream>

#include "leo/core/atomic_file.h"
#include "leo/core/binary_state.h"
#include "leo/core/build_info.h"
#include "leo/core/error.h"
#include "leo/core/output_folder.h"
#include "leo/core/progress.h"
#include "leo/core/time.h"
#include "leo/detect/detections_csv.h"
#include "leo/eventcam/io/aps_files.h"
#include "leo/eventcam/io/event_files.h"
#include "leo/eventcam/io/frame_sequence.h"
#include "leo/render/path_tracer.h"
#include "leo/sim/bench_scene.h"
#include "leo/sim/evaluation.h"
#include "leo/sim/labels_csv.h"
#include "leo/sim/render_quality.h"
#include "leo/sim/run_checkpoint.h"
#include "leo/sim/run_manifest.h"
#include "leo/sim/run_plots.h"
#include "leo/sim/run_size.h"

namespace leo::sim {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

nlohmann::json runOptionsJson(const RunOptions& o) {
  return {{"start_s", o.start_s},
          {"end_s", o.end_s},
          {"time_sampling", o.sampling.adaptive ? "adaptive" : "fixed"},
          {"render_rate_hz", o.sampling.rate_hz},
          {"min_rate_hz", o.sampling.min_rate_hz},
          {"max_rate_hz", o.sampling.max_rate_hz},
          {"max_log_change", o.sampling.max_log_change},
          {"change_quantile", o.sampling.quantile},
          {"samples_per_pixel", o.samples_per_pixel},
          {"max_depth", o.max_depth},
          {"quality", renderQualityJson(o)},
          {"write_frames", o.write_frames},
          {"event_formats", o.event_formats},
          {"write_animation", o.write_animation},
          {"segment_s", o.segment_s}};
}

// Segment ends: whole numbers of APS frames (at an exposure's end, so no exposure is open across a
// checkpoint), or plain times without APS; the last one is the run's end.
std::vector<std::int64_t> segmentEnds(const RunOptions& o, const eventcam::ApsRecorder* aps, std::int64_t start_ns, std::int64_t end_ns) {
  std::vector<std::int64_t> ends;
  if (aps) {
    const auto per_segment = static_cast<std::uint64_t>(std::max(1.0, std::round(o.segment_s * aps->options().frame_rate_hz)));
    for (std::uint64_t k = per_segment - 1;; k += per_segment) {
      const std::int64_t t = aps->exposureEndNs(k);
      if (t >= end_ns) break;
      ends.push_back(t);
    }
  } else {
    for (int j = 1;; ++j) {
      const std::int64_t t = start_ns + secondsToNs(j * o.segment_s);
      if (t >= end_ns) break;
      ends.push_back(t);
    }
  }
  ends.push_back(end_ns);
  return ends;
}

// Everything the loop carries from one frame to the next besides the DVS and APS state.
struct LoopState {
  std::int64_t t_ns = 0;          // the last rendered time
  double log_rate_per_s = 0.0;    // predicted log-intensity change rate after it
  std::uint64_t frames = 0;       // rendered so far
  std::vector<float> lux;         // its sensor-plane illuminance (the adaptive sampler's reference)
};

void writeLoopState(StateWriter& w, const LoopState& s) {
  w.tag("LEORUN01");
  w.value(s.t_ns);
  w.value(s.log_rate_per_s);
  w.value(s.frames);
  w.value<std::uint64_t>(s.lux.size());
  w.vector(s.lux);
}

LoopState readLoopState(StateReader& r) {
  r.tag("LEORUN01");
  LoopState s;
  s.t_ns = r.value<std::int64_t>();
  s.log_rate_per_s = r.value<double>();
  s.frames = r.value<std::uint64_t>();
  s.lux = r.vector<float>(r.value<std::uint64_t>());
  return s;
}

}  // namespace

nlohmann::json runIdentity(const Scenario& s, const RunOptions& o) {
  return {{"config", s.resolved ? configToJson(*s.resolved) : nlohmann::json(nullptr)},
          {"seed", s.seed},
          {"variant", s.variant},
          {"run_options", runOptionsJson(o)},
          {"git_hash", buildInfo().git_hash}};
}

nlohmann::json finishedRunKey(const fs::path& out) {
  if (!fs::exists(out / "summary.json") || fs::exists(out / ".resume")) return nullptr;
  std::ifstream m(out / "manifest.json");
  const auto manifest = nlohmann::json::parse(m, nullptr, false);
  return !manifest.is_discarded() && manifest.is_object() ? manifest.value("resume_key", nlohmann::json()) : nlohmann::json();
}

std::optional<nlohmann::json> finishedRunSummary(const fs::path& out, const nlohmann::json& identity) {
  if (finishedRunKey(out) != identity) return std::nullopt;
  std::ifstream j(out / "summary.json");
  auto summary = nlohmann::json::parse(j, nullptr, false);
  if (summary.is_discarded()) return std::nullopt;
  return summary;
}

namespace {
void removeRunFiles(const fs::path& out) {
  // What a run writes, and nothing else the folder may hold: a stale events.txt beside a new
  // events.h5 would pass for the new run's.
  for (const char* name : {"summary.json", "manifest.json", "events.h5", "events.txt", "events.npy", "events.aedat4", "labels.csv", "saturation.csv",
                           "detections.csv", "detections_timing.csv", "aps", "frames", "plots", ".resume"}) {
    std::error_code ec;
    fs::remove_all(out / name, ec);
    if (ec) throw InputError(fmt::format("{}: cannot remove the old run's {} ({})", out.string(), name, ec.message()));
  }
}
}  // namespace

std::optional<detect::RingFilter> checkRunInputs(const Scenario& s, const RunOptions& o) {
  checkRunSize(s, o);
  checkBenchTextures(s.look);
  if (!s.model) return std::nullopt;
  return detect::RingFilter::load(*s.model);
}

RunSummary runScenario(const Scenario& s, const RunOptions& o, const fs::path& out) {
  o.check();
  const auto t_begin = Clock::now();
  const nlohmann::json key = runIdentity(s, o);
  // A finished run of the same settings is not redone.
  if (auto summary = finishedRunSummary(out, key)) {
    spdlog::info("{}: already finished with these settings; nothing to do", out.string());
    return {std::move(*summary)};
  }
  // Everything that can fail on the user's input fails here, before a frame is rendered.
  const std::optional<detect::RingFilter> filter = checkRunInputs(s, o);
  if (!finishedRunKey(out).is_null()) {
    if (!o.replace_other_run)
      throw InputError(fmt::format("{}: holds a finished run with other settings (config, seed, run options or build); "
                                   "give another --out, or --replace to remove it and run these",
                                   out.string()));
    removeRunFiles(out);
  } else if (o.replace_other_run && RunCheckpoint::holdsOtherRun(out, key)) {
    removeRunFiles(out);
  }
  prepareOutputFolder(out);
  const RunCheckpoint checkpoint(out, key);
  RunManifest manifest("run", s.source_file, s.resolved.get(), s.seed);
  manifest.set("run_options", runOptionsJson(o));
  if (!s.variant.empty()) manifest.set("variant", s.variant);
  manifest.set("resume_key", key);
  manifest.write(out, false);

  const std::int64_t start_ns = secondsToNs(o.start_s), end_ns = secondsToNs(o.end_s >= 0.0 ? o.end_s : s.endTime());
  const render::Scene scene(buildBenchScene(s.bench, s.lighting, s.look));
  const render::CameraModel camera(s.bench.camera);
  const render::RenderOptions ro = renderOptionsFor(s, o);
  eventcam::DvsOptions dvs_options = s.dvs;
  dvs_options.threads = o.threads;
  eventcam::DvsEmulator dvs(dvs_options);
  std::unique_ptr<eventcam::ApsRecorder> aps;
  if (s.aps_enabled) aps = std::make_unique<eventcam::ApsRecorder>(s.aps, start_ns);
  const std::vector<float> cosines =
      eventcam::chiefRayCosines(camera.width(), camera.height(), camera.fx(), camera.principalPoint().x(), camera.principalPoint().y());

  const std::vector<std::int64_t> ends = segmentEnds(o, aps.get(), start_ns, end_ns);
  std::vector<std::int64_t> forced = ends;
  if (aps) {
    const auto sub = aps->subFrameTimes(start_ns, end_ns);
    forced.insert(forced.end(), sub.begin(), sub.end());
  }
  const RenderSchedule schedule(o.sampling, start_ns, end_ns, forced);

  LoopState loop;
  const int resumed = checkpoint.finishedSegments();
  if (resumed > 0) {
    checkpoint.readState(resumed - 1, [&](std::istream& in, const std::string& what) {
      StateReader r(in, what);
      loop = readLoopState(r);
      dvs.readState(in, what);
      if (aps) aps->readState(in, what);
    });
    spdlog::info("{}: resuming after {} finished segment(s) of {}", out.string(), resumed, ends.size());
  }

  // Frames still to render, estimated from the fixed rate or the adaptive minimum, for progress.
  const double rate_guess = o.sampling.adaptive ? o.sampling.min_rate_hz : o.sampling.rate_hz;
  Progress progress("run " + s.name, static_cast<std::uint64_t>(static_cast<double>(end_ns - (resumed ? loop.t_ns : start_ns)) * kSecondsPerNs * rate_guess) + 1, "frames");
  for (int seg = resumed; seg < static_cast<int>(ends.size()); ++seg) {
    RunSegment segment;
    RenderReasonCounts reasons;
    double render_s = 0.0, sensor_s = 0.0, mean_spp_sum = 0.0;
    bool first = loop.frames == 0;
    for (;;) {
      std::int64_t t_ns = start_ns;
      RenderReason why = RenderReason::kStart;
      if (!first && !schedule.next(loop.t_ns, loop.log_rate_per_s, t_ns, why)) break;
      if (!first && t_ns > ends[static_cast<size_t>(seg)]) break;
      first = false;
      const double t = nsToSeconds(t_ns);
      const auto r0 = Clock::now();
      const auto instant = scene.at(s.groupPosesAt(t), s.groupPosesAt(t + kMotionAovDtS), kMotionAovDtS);
      render::Frame frame = render::renderFrame(*instant, camera, s.bench.world_from_cam, ro);
      const auto r1 = Clock::now();
      mean_spp_sum += render::meanSamplesPerPixel(frame.samples);
      if (o.write_frames) {
        addBenchMasks(frame);
        render::writeFrameExr((out / "frames" / fmt::format("{:06d}.exr", loop.frames)).string(), frame);
      }

      std::vector<float> lux = frame.luminance;
      eventcam::applyOptics(lux, cosines, s.optics);
      dvs.addFrame(lux, t_ns);
      eventcam::EventStream batch = dvs.takeEvents();
      segment.events.insert(segment.events.end(), batch.begin(), batch.end());
      if (aps) {
        std::vector<float> aps_lux;
        if (s.aps.colour) {
          aps_lux = frame.rgb;
          eventcam::applyOptics(aps_lux, cosines, s.optics, 3);
        } else {
          aps_lux = lux;
        }
        aps->addSubFrame(aps_lux, t_ns);
        for (const eventcam::ApsFrame& f : aps->takeFrames()) {
          const std::uint64_t k = f.index;
          eventcam::writeApsPng(out / "aps" / fmt::format("{:06d}.png", k), f, s.aps.adc_bits);
          eventcam::writeApsExr(out / "aps" / fmt::format("{:06d}.exr", k), f);
          const std::vector<std::uint8_t> roi = mockupMask(frame);
          const auto roi_pixels = static_cast<std::uint64_t>(std::count(roi.begin(), roi.end(), std::uint8_t{1}));
          SaturationRow row{k, nsToSeconds(f.t_start_ns), nsToSeconds(f.t_end_ns), f.saturatedPercent(), std::nullopt, roi_pixels};
          if (roi_pixels > 0) row.roi_saturated_percent = f.saturatedPercent(roi);
          segment.saturation.push_back(row);
        }
      }
      if (o.sampling.adaptive) {
        // ESIM's prediction from the motion AOV (∇log E · v), and what the last two frames show
        // (lighting changes, glints the motion cannot predict): the larger sets the pace.
        const double from_motion = motionLogChangeRatePerS(lux, frame.motion_px_s, camera.width(), camera.height(), s.dvs.dark_illuminance_lux, o.sampling.quantile);
        const double from_frames = loop.frames > 0 ? logChangeRatePerS(loop.lux, lux, nsToSeconds(t_ns - loop.t_ns), s.dvs.dark_illuminance_lux,
                                                                      o.sampling.quantile)
                                                   : 0.0;
        loop.log_rate_per_s = std::max(from_motion, from_frames);
      }
      const auto r2 = Clock::now();
      render_s += seconds(r1 - r0);
      sensor_s += seconds(r2 - r1);
      segment.labels.push_back({t, computeRingTruth(camera, s.camFromRingAt(t), s.bench.port)});
      ++reasons[renderReasonName(why)];
      loop.t_ns = t_ns;
      loop.lux = std::move(lux);
      ++loop.frames;
      progress.advance();
      if (t_ns == ends[static_cast<size_t>(seg)]) break;
    }
    segment.info = {{"render_s", render_s}, {"sensor_s", sensor_s}, {"mean_spp_sum", mean_spp_sum}, {"frames_by_reason", reasons}};
    checkpoint.writeSegment(seg, segment, [&](std::ostream& state) {
      StateWriter w(state);
      writeLoopState(w, loop);
      dvs.writeState(state);
      if (aps) aps->writeState(state);
    });
  }
  progress.finish();

  // Assemble the segments into the run's files.
  eventcam::EventStream events;
  std::vector<LabelRow> labels;
  std::vector<SaturationRow> saturation;
  double render_s = 0.0, sensor_s = 0.0, mean_spp_sum = 0.0;
  RenderReasonCounts reasons;
  for (int seg = 0; seg < static_cast<int>(ends.size()); ++seg) {
    RunSegment part = checkpoint.readSegment(seg);
    events.insert(events.end(), part.events.begin(), part.events.end());
    labels.insert(labels.end(), part.labels.begin(), part.labels.end());
    saturation.insert(saturation.end(), part.saturation.begin(), part.saturation.end());
    render_s += part.info.value("render_s", 0.0);
    sensor_s += part.info.value("sensor_s", 0.0);
    mean_spp_sum += part.info.value("mean_spp_sum", 0.0);
    for (const auto& [why, n] : part.info["frames_by_reason"].items()) reasons[why] += n.get<long>();
  }
  const eventcam::EventFileInfo size{camera.width(), camera.height()};
  nlohmann::json outputs = {{"events", {"events.h5"}}, {"labels", "labels.csv"}, {"summary", "summary.json"}};
  eventcam::writeEvents(out / "events.h5", events, size);
  for (const auto& format : o.event_formats) {
    eventcam::writeEvents(out / ("events." + format), events, size);
    outputs["events"].push_back("events." + format);
  }
  writeLabelsCsv(out / "labels.csv", labels);
  if (aps) {
    writeSaturationCsv(out / "saturation.csv", saturation);
    plotSaturation(out / "plots" / "saturation.png", saturation);
    outputs["aps"] = "aps/";
    outputs["saturation"] = "saturation.csv";
  }

  // Detection on the event stream, scored against the ground truth at each window's mid time.
  nlohmann::json detection = nullptr;
  double detect_s = 0.0;
  std::vector<detect::WindowDetection> detections;
  std::optional<Evaluation> evaluation;
  if (filter) {
    const auto d0 = Clock::now();
    detections = detect::DetectionPipeline(*filter, camera, s.detection).run(events);
    detect_s = seconds(Clock::now() - d0);
    detect::writeDetectionsCsv(out / "detections.csv", detections);
    detect::writeDetectionTimingCsv(out / "detections_timing.csv", detections);
    EvaluationOptions scoring;
    scoring.roll_symmetry_deg = s.detection.markers.symmetryDeg();
    evaluation = evaluateDetections(detections, labels, scoring);
    plotCentreErrors(out / "plots" / "centre_error.png", *evaluation);
    detection = evaluation->json();
    outputs["detections"] = "detections.csv";
    outputs["detection_timing"] = "detections_timing.csv";
  }
  if (aps) plotDetectionAndSaturation(out / "plots" / "detection.png", evaluation ? &*evaluation : nullptr, saturation);
  if (o.write_animation && writeEventAnimation(out / "plots" / "event_frames.avi", events, camera.width(), camera.height(),
                                                s.model ? &detections : nullptr, labels, AnimationOptions{}))
    outputs["animation"] = "plots/event_frames.avi";
  outputs["plots"] = "plots/";
  if (o.write_frames) {
    // The index `leosim events --frames` reads: a run's frames are a frame source as they stand.
    std::vector<eventcam::FrameEntry> index;
    for (size_t k = 0; k < labels.size(); ++k) index.push_back({fmt::format("{:06d}.exr", k), labels[k].t_s});
    eventcam::writeFrameIndex(out / "frames", index);
    outputs["frames"] = "frames/";
  }

  std::size_t on = 0, noise = 0;
  for (const auto& e : events) {
    on += e.polarity > 0;
    noise += e.label != eventcam::EventLabel::kSignal;
  }
  const double span = nsToSeconds(end_ns - start_ns);
  nlohmann::json sat = nullptr;
  if (aps) {
    double mean = 0.0, max = 0.0, whole = 0.0;
    std::size_t n = 0;
    for (const auto& r : saturation) {
      whole += r.saturated_percent;
      if (!r.roi_saturated_percent) continue;
      mean += *r.roi_saturated_percent, max = std::max(max, *r.roi_saturated_percent), ++n;
    }
    sat = {{"frames", saturation.size()},
           {"rgb_roi_percent", n ? nlohmann::json{{"mean", mean / static_cast<double>(n)}, {"max", max}} : nlohmann::json(nullptr)},
           {"whole_frame_percent_mean", saturation.empty() ? 0.0 : whole / static_cast<double>(saturation.size())},
           {"exposure_s", s.aps.exposure_s},
           {"colour", s.aps.colour}};
  }
  long frames = 0;
  for (const auto& [why, n] : reasons) frames += n;
  RunSummary summary;
  summary.json = {
      {"scenario", s.name},
      {"simulated_s", span},
      {"events", {{"count", events.size()}, {"rate_hz", span > 0 ? static_cast<double>(events.size()) / span : 0.0},
                  {"on_fraction", events.empty() ? 0.0 : static_cast<double>(on) / static_cast<double>(events.size())},
                  {"noise_fraction", events.empty() ? 0.0 : static_cast<double>(noise) / static_cast<double>(events.size())}}},
      {"render", {{"frames", frames}, {"frames_by_reason", reasons}, {"time_sampling", o.sampling.adaptive ? "adaptive" : "fixed"},
                  {"samples_per_pixel", o.samples_per_pixel},
                  {"quality", renderQualityJson(o)},
                  {"samples_per_pixel_mean", frames > 0 ? mean_spp_sum / static_cast<double>(frames) : 0.0},
                  {"why", o.sampling.adaptive ? fmt::format("adaptive: next frame when the predicted log change reaches {} (quantile {} of pixels), "
                                                            "between {} and {} frames/s; plus every APS sub-frame and checkpoint",
                                                            o.sampling.max_log_change, o.sampling.quantile, o.sampling.min_rate_hz, o.sampling.max_rate_hz)
                                              : fmt::format("fixed rate {} frames/s, plus every APS sub-frame and checkpoint", o.sampling.rate_hz)}}},
      {"detection", detection},
      {"saturation", sat},
      {"timing", {{"render_s", render_s}, {"sensor_s", sensor_s}, {"detect_s", detect_s},
                  {"total_s", seconds(Clock::now() - t_begin)}, {"resumed_after_segments", resumed}}}};
  writeFileAtomically(out / "summary.json", summary.json.dump(2) + "\n");
  manifest.set("outputs", outputs);
  manifest.write(out, true);
  checkpoint.remove();
  return summary;
}

}  // namespace leo::sim
