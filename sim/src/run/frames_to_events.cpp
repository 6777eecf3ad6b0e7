#include "leo/sim/run/frames_to_events.h"

#include <fmt/format.h>
#include <tbb/info.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>

#include "leo/core/time.h"
#include "leo/eventcam/io/media_codecs.h"
#include "leo/sim/run/sensor_chain.h"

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
  eventcam::DvsOptions dvs_in_arena = dvs_options;
  dvs_in_arena.threads = 0;  // the emulator shares the pipeline's arena
  SensorChain sensor(s, dvs_in_arena, !o.aps_out.empty(), std::nullopt);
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
      sensor.applyLens(f->decoded.luminance_cd_m2);
      if (!f->decoded.rgb.empty()) sensor.applyLens(f->decoded.rgb, 3);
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
    SensorChain::Sensed sensed = sensor.sense(f->decoded.luminance_cd_m2, f->decoded.rgb, t_ns);
    result.events.insert(result.events.end(), sensed.events.begin(), sensed.events.end());
    for (const auto& frame : sensed.aps_frames) {
      write_aps_frame(o.aps_out, frame, s.aps.adc_bits);
      result.saturation.push_back({frame.index, nsToSeconds(frame.t_start_ns), nsToSeconds(frame.t_end_ns), frame.saturatedPercent(),
                                   std::nullopt, 0, std::nullopt, 0});
    }
    ++result.frames;
    if (o.on_frame) o.on_frame();
  };

  // The cores this process may use (its affinity mask: a Slurm job's, a container's), not the
  // machine's: an arena wider than that makes TBB warn on stderr and gains nothing.
  const int threads = o.threads > 0 ? o.threads : std::max(1, tbb::info::default_concurrency());
  const auto tokens = static_cast<std::size_t>(std::max(2, threads * std::max(1, o.read_ahead_per_thread)));
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_pipeline(
        tokens, tbb::make_filter<void, std::shared_ptr<FrameInFlight>>(tbb::filter_mode::serial_in_order, read) &
                    tbb::make_filter<std::shared_ptr<FrameInFlight>, std::shared_ptr<FrameInFlight>>(tbb::filter_mode::parallel, decode) &
                    tbb::make_filter<std::shared_ptr<FrameInFlight>, void>(tbb::filter_mode::serial_in_order, sense));
  });
  const eventcam::EventStream held = sensor.flushEvents();
  result.events.insert(result.events.end(), held.begin(), held.end());
  return result;
}

}  // namespace leo::sim
