#include "leo/sim/frames_to_events.h"

#include <fmt/format.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <exception>
#include <memory>
#include <thread>

#include "leo/core/time.h"
#include "leo/eventcam/aps.h"
#include "leo/eventcam/io/media_codecs.h"
#include "leo/eventcam/optics.h"
#include "leo/render/camera_model.h"

namespace leo::sim {
namespace {

// One frame on its way through the pipeline.
struct FrameInFlight {
  eventcam::PendingFrame pending;
  eventcam::DecodedFrame decoded;  // luminance and RGB turned into sensor-plane lux by the lens
  std::exception_ptr decode_error;
};
}  // namespace

FramesToEventsResult framesToEvents(eventcam::FrameSource& source, const Scenario& s, const eventcam::DvsOptions& dvs_options,
                                    const FramesToEventsOptions& o) {
  const render::CameraModel camera(s.bench.camera);
  const std::vector<float> cosines =
      eventcam::chiefRayCosines(camera.width(), camera.height(), camera.fx(), camera.principalPoint().x(), camera.principalPoint().y());
  eventcam::DvsOptions dvs_in_arena = dvs_options;
  dvs_in_arena.threads = 0;  // the emulator shares the pipeline's arena
  eventcam::DvsEmulator dvs(dvs_in_arena);
  std::unique_ptr<eventcam::ApsRecorder> aps;
  FramesToEventsResult result;

  const auto write_aps_frame = eventcam::mediaCodecs().write_aps_frame;
  if (!o.aps_out.empty() && !write_aps_frame) throw eventcam::MediaCodecsMissing("--aps-out " + o.aps_out.string());
  auto read = [&](tbb::flow_control& control) -> std::shared_ptr<FrameInFlight> {
    std::optional<eventcam::PendingFrame> next = source.next();
    if (!next) {
      control.stop();
      return nullptr;
    }
    auto f = std::make_shared<FrameInFlight>();
    f->pending = std::move(*next);
    return f;
  };
  // A bad frame's error waits for its turn in the in-order stage: with frames decoded in
  // parallel, whichever thread failed first would otherwise name the frame, and the message would
  // depend on scheduling instead of naming the earliest bad frame.
  auto decode = [&](std::shared_ptr<FrameInFlight> f) {
    try {
      f->decoded = f->pending.decode();
      eventcam::applyOptics(f->decoded.luminance_cd_m2, cosines, s.optics);
      if (!f->decoded.rgb.empty()) eventcam::applyOptics(f->decoded.rgb, cosines, s.optics, 3);
    } catch (...) {
      f->decode_error = std::current_exception();
    }
    return f;
  };
  auto sense = [&](std::shared_ptr<FrameInFlight> f) {
    if (f->decode_error) std::rethrow_exception(f->decode_error);
    const std::int64_t t_ns = secondsToNs(f->pending.t_s);
    if (result.frames == 0) result.first_t_s = f->pending.t_s;
    result.last_t_s = f->pending.t_s;
    dvs.addFrame(f->decoded.luminance_cd_m2, t_ns);
    const eventcam::EventStream batch = dvs.takeEvents();
    result.events.insert(result.events.end(), batch.begin(), batch.end());
    if (!o.aps_out.empty()) {
      if (!aps) aps = std::make_unique<eventcam::ApsRecorder>(s.aps, t_ns);
      aps->addSubFrame(s.aps.colour ? f->decoded.rgb : f->decoded.luminance_cd_m2, t_ns);
      for (const auto& frame : aps->takeFrames()) {
        write_aps_frame(o.aps_out, frame, s.aps.adc_bits);
        result.saturation.push_back({frame.index, nsToSeconds(frame.t_start_ns), nsToSeconds(frame.t_end_ns),
                                     frame.saturatedPercent(), std::nullopt, 0});
      }
    }
    ++result.frames;
    if (o.on_frame) o.on_frame();
  };

  const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const auto tokens = static_cast<std::size_t>(std::max(2, threads * std::max(1, o.read_ahead_per_thread)));
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_pipeline(tokens, tbb::make_filter<void, std::shared_ptr<FrameInFlight>>(tbb::filter_mode::serial_in_order, read) &
                                       tbb::make_filter<std::shared_ptr<FrameInFlight>, std::shared_ptr<FrameInFlight>>(tbb::filter_mode::parallel, decode) &
                                       tbb::make_filter<std::shared_ptr<FrameInFlight>, void>(tbb::filter_mode::serial_in_order, sense));
  });
  return result;
}

}  // namespace leo::sim
