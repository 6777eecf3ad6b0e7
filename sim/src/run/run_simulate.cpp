// `leosim run`'s simulation: frames rendered when the schedule says, each through the sensor chain,
// with the ring's ground truth at its time; segment by segment into the checkpoint.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "leo/core/binary_state.h"
#include "leo/core/kill_point.h"
#include "leo/core/progress.h"
#include "leo/core/time.h"
#include "leo/eventcam/io/aps_files.h"
#include "leo/render/path_tracer.h"
#include "leo/sim/bench/bench_scene.h"
#include "leo/sim/run/render_quality.h"
#include "leo/sim/truth/ring_truth.h"
#include "run_steps.h"

namespace leo::sim::run_steps {
namespace fs = std::filesystem;

namespace {

// Segment ends: whole numbers of APS frames (at an exposure's end, so no exposure is open across a
// checkpoint), or plain times without APS; the last one is the run's end.
std::vector<std::int64_t> segmentEnds(const RunOptions& o, const eventcam::ApsRecorder* aps, std::int64_t start_ns, std::int64_t end_ns) {
  std::vector<std::int64_t> ends;
  if (aps) {
    const auto per_segment = static_cast<std::uint64_t>(std::max(1.0, std::round(o.segment_s * aps->options().frame_rate_hz)));
    for (std::uint64_t k = per_segment - 1;; k += per_segment) {
      const std::int64_t t = aps->readOutNs(k);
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

// Everything the loop carries from one frame to the next besides the sensor's state.
struct LoopState {
  std::int64_t t_ns = 0;        // the last rendered time
  double log_rate_per_s = 0.0;  // predicted log-intensity change rate after it
  std::uint64_t frames = 0;     // rendered so far
  std::vector<float> lux;       // its sensor-plane illuminance (the adaptive sampler's reference)
  // The samples the next frame need not trace again. Not in the checkpoint: every segment restarts
  // it after the segment's previous frame (static_sample_cache.h says why), which a resumed run
  // knows from t_ns.
  render::StaticSampleCache still_samples;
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

// What stays fixed over the whole simulation.
struct Simulation {
  const Scenario& s;
  const RunOptions& o;
  const fs::path& out;
  render::Scene scene;
  render::CameraModel camera;
  render::RenderOptions render_options;
};

// The APS frames a sensed frame completed, written, with their saturation over the whole frame, over
// the mock-up and over the ring.
void recordApsFrames(const Simulation& sim, const render::Frame& frame, const std::vector<eventcam::ApsFrame>& aps_frames,
                     RunSegment& segment) {
  if (aps_frames.empty()) return;
  // The same for every exposure this frame ends.
  const std::vector<std::uint8_t> roi = mockupMask(frame), ring = ringMask(frame);
  const auto roi_pixels = static_cast<std::uint64_t>(std::count(roi.begin(), roi.end(), std::uint8_t{1}));
  const auto ring_pixels = static_cast<std::uint64_t>(std::count(ring.begin(), ring.end(), std::uint8_t{1}));
  for (const eventcam::ApsFrame& f : aps_frames) {
    const std::uint64_t k = f.index;
    eventcam::writeApsPng(sim.out / "aps" / fmt::format("{:06d}.png", k), f, sim.s.aps.adc_bits);
    eventcam::writeApsExr(sim.out / "aps" / fmt::format("{:06d}.exr", k), f);
    SaturationRow row{
        k, nsToSeconds(f.t_start_ns), nsToSeconds(f.t_end_ns), f.saturatedPercent(), std::nullopt, roi_pixels, std::nullopt, ring_pixels};
    if (roi_pixels > 0) row.roi_saturated_percent = f.saturatedPercent(roi);
    if (ring_pixels > 0) row.ring_saturated_percent = f.saturatedPercent(ring);
    segment.saturation.push_back(row);
  }
}

// The adaptive sampler's pace after this frame (pacingLogRatePerS).
double predictedLogRatePerS(const Simulation& sim, const LoopState& loop, const render::Frame& frame, const std::vector<float>& lux,
                            std::int64_t t_ns) {
  const auto& sampling = sim.o.sampling;
  const double dark = sim.s.dvs.darkIlluminanceLux();
  const double from_motion =
      motionLogChangeRatePerS(lux, frame.motion_px_s, sim.camera.width(), sim.camera.height(), dark, sampling.quantile);
  return pacingLogRatePerS(from_motion, loop.frames > 0 ? &loop.lux : nullptr, lux, nsToSeconds(t_ns - loop.t_ns), dark, sampling.quantile);
}

struct FrameTimes {
  double render_s = 0.0, sensor_s = 0.0, spp = 0.0;
};

// The bench at t_ns, with the motion that the AOVs and the shutter see.
std::unique_ptr<render::SceneInstant> instantAt(const Simulation& sim, std::int64_t t_ns) {
  const double t = nsToSeconds(t_ns);
  return sim.scene.at(sim.s.groupPosesAt(t), sim.s.groupPosesAt(t + kMotionAovDtS), kMotionAovDtS);
}

// One frame at t_ns: rendered (and written, when asked), sensed, labelled; the loop moves on to it.
FrameTimes simulateFrame(const Simulation& sim, SensorChain& sensor, std::int64_t t_ns, LoopState& loop, RunSegment& segment) {
  const double t = nsToSeconds(t_ns);
  const auto r0 = Clock::now();
  const auto instant = instantAt(sim, t_ns);
  render::Frame frame = render::renderFrame(*instant, sim.camera, sim.s.bench.world_from_cam, sim.render_options, &loop.still_samples);
  const auto r1 = Clock::now();
  FrameTimes times;
  times.spp = render::meanSamplesPerPixel(frame.samples);
  if (sim.o.write_frames) {
    addBenchMasks(frame);
    render::writeFrameExr((sim.out / "frames" / fmt::format("{:06d}.exr", loop.frames)).string(), frame);
  }
  std::vector<float> lux = frame.luminance;
  sensor.applyLens(lux);
  std::vector<float> rgb_lux;
  if (sensor.colourAps()) {
    rgb_lux = frame.rgb;
    sensor.applyLens(rgb_lux, 3);
  }
  SensorChain::Sensed sensed = sensor.sense(lux, rgb_lux, t_ns);
  segment.events.insert(segment.events.end(), sensed.events.begin(), sensed.events.end());
  recordApsFrames(sim, frame, sensed.aps_frames, segment);
  if (sim.o.sampling.adaptive) loop.log_rate_per_s = predictedLogRatePerS(sim, loop, frame, lux, t_ns);
  const auto r2 = Clock::now();
  times.render_s = seconds(r1 - r0), times.sensor_s = seconds(r2 - r1);
  segment.labels.push_back({t, computeRingTruth(sim.camera, sim.s.camFromRingAt(t), sim.s.bench.port)});
  loop.t_ns = t_ns;
  loop.lux = std::move(lux);
  ++loop.frames;
  return times;
}

// The frames of segment `seg`, up to its end (the first frame of the run at its start).
RunSegment simulateSegment(const Simulation& sim, const RunPlan& plan, int seg, SensorChain& sensor, LoopState& loop, Progress& progress) {
  RunSegment segment;
  RenderReasonCounts reasons;
  double render_s = 0.0, sensor_s = 0.0, mean_spp_sum = 0.0;
  const std::int64_t end_ns = plan.segment_ends_ns[static_cast<size_t>(seg)];
  bool first = loop.frames == 0;
  // Whether or not the run stopped at the checkpoint before, the segment starts with a key frame.
  if (!first) loop.still_samples.restartAfter(*instantAt(sim, loop.t_ns));
  for (;;) {
    std::int64_t t_ns = plan.start_ns;
    RenderReason why = RenderReason::kStart;
    if (!first && !plan.schedule.next(loop.t_ns, loop.log_rate_per_s, t_ns, why)) break;
    if (!first && t_ns > end_ns) break;
    first = false;
    const FrameTimes times = simulateFrame(sim, sensor, t_ns, loop, segment);
    render_s += times.render_s, sensor_s += times.sensor_s, mean_spp_sum += times.spp;
    ++reasons[renderReasonName(why)];
    progress.advance();
    killPointAfterFrame();
    if (t_ns == end_ns) break;
  }
  if (seg + 1 == static_cast<int>(plan.segment_ends_ns.size())) {  // the run's end: nothing later can pass them
    const eventcam::EventStream held = sensor.flushEvents();
    segment.events.insert(segment.events.end(), held.begin(), held.end());
  }
  segment.info = {{"render_s", render_s}, {"sensor_s", sensor_s}, {"mean_spp_sum", mean_spp_sum}, {"frames_by_reason", reasons}};
  return segment;
}

}  // namespace

RunPlan planRun(const RunOptions& o, const eventcam::ApsRecorder* aps, std::int64_t start_ns, std::int64_t end_ns) {
  std::vector<std::int64_t> ends = segmentEnds(o, aps, start_ns, end_ns);
  std::vector<std::int64_t> forced = ends;
  if (aps) {
    const auto sub = aps->subFrameTimes(start_ns, end_ns);
    forced.insert(forced.end(), sub.begin(), sub.end());
  }
  return RunPlan{start_ns, end_ns, ends, RenderSchedule(o.sampling, start_ns, end_ns, std::move(forced))};
}

int simulateSegments(const Scenario& s, const RunOptions& o, const fs::path& out, const RunPlan& plan, const RunCheckpoint& checkpoint,
                     SensorChain& sensor) {
  const Simulation sim{
      s, o, out, render::Scene(buildBenchScene(s.bench, s.lighting, s.look)), render::CameraModel(s.bench.camera), renderOptionsFor(s, o)};
  LoopState loop;
  const int resumed = checkpoint.finishedSegments();
  const auto segments = static_cast<int>(plan.segment_ends_ns.size());
  if (resumed > 0) {
    checkpoint.readState(resumed - 1, [&](std::istream& in, const std::string& what) {
      StateReader r(in, what);
      loop = readLoopState(r);
      sensor.readState(in, what);
    });
    spdlog::info("{}: resuming after {} finished segment(s) of {}", out.string(), resumed, segments);
  }
  // Frames still to render, estimated from the fixed rate or the adaptive minimum, for progress.
  const double rate_guess = o.sampling.adaptive ? o.sampling.min_rate_hz : o.sampling.rate_hz;
  const double remaining_s = static_cast<double>(plan.end_ns - (resumed ? loop.t_ns : plan.start_ns)) * kSecondsPerNs;
  Progress progress("run " + s.name, static_cast<std::uint64_t>(remaining_s * rate_guess) + 1, "frames");
  for (int seg = resumed; seg < segments; ++seg) {
    const RunSegment segment = simulateSegment(sim, plan, seg, sensor, loop, progress);
    checkpoint.writeSegment(seg, segment, [&](std::ostream& state) {
      StateWriter w(state);
      writeLoopState(w, loop);
      sensor.writeState(state);
    });
    killPointAfterSegment();
  }
  progress.finish();
  return resumed;
}

}  // namespace leo::sim::run_steps
