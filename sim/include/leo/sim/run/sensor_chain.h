#pragma once
// What the DAVIS-346 makes of a frame, for `leosim run` (rendered frames) and `leosim events` (frames
// from files): the lens turns scene luminance into sensor-plane illuminance (vignetting, f-number),
// then the DVS turns it into events and the APS, when the scenario has one, integrates it into
// exposures. The lens step is a pure function of the frame and may run on any thread; sensing must
// see the frames in order.
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "leo/eventcam/aps.h"
#include "leo/eventcam/dvs.h"
#include "leo/eventcam/event.h"
#include "leo/sim/config/scenario.h"

namespace leo::sim {

class SensorChain {
 public:
  // with_aps: record APS exposures too (a run: the scenario's `aps.enabled`; `leosim events`: when
  // asked for them). aps_start_ns: when the first exposure starts; without it, at the first frame.
  SensorChain(const Scenario& scenario, const eventcam::DvsOptions& dvs, bool with_aps, std::optional<std::int64_t> aps_start_ns);

  // Scene luminance (cd/m², 1 or 3 channels a pixel) to sensor-plane lux, in place.
  void applyLens(std::vector<float>& cd_m2, int channels = 1) const;

  struct Sensed {
    eventcam::EventStream events;
    std::vector<eventcam::ApsFrame> aps_frames;  // exposures this frame completed
  };
  // One frame in sensor-plane lux at t_ns: luminance for the DVS, and for a colour APS its RGB
  // (ignored otherwise).
  Sensed sense(const std::vector<float>& luminance_lux, const std::vector<float>& rgb_lux, std::int64_t t_ns);

  // At the end of the stream: the events the DVS held back (its jitter may still reorder them).
  eventcam::EventStream flushEvents() { return dvs_.flushEvents(); }

  bool colourAps() const { return with_aps_ && scenario_.aps.colour; }
  // The APS recorder, once it exists (at construction with a start time, else at the first frame).
  const eventcam::ApsRecorder* aps() const { return aps_.get(); }

  // For resuming: the DVS state, then the APS state where there is one.
  void writeState(std::ostream& out) const;
  void readState(std::istream& in, const std::string& what);

 private:
  const Scenario& scenario_;
  std::vector<float> cosines_;
  eventcam::DvsEmulator dvs_;
  bool with_aps_ = false;
  std::unique_ptr<eventcam::ApsRecorder> aps_;
};

}  // namespace leo::sim
