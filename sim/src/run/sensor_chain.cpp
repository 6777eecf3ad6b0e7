#include "leo/sim/run/sensor_chain.h"

#include <stdexcept>

#include "leo/eventcam/optics.h"
#include "leo/render/camera_model.h"

namespace leo::sim {

SensorChain::SensorChain(const Scenario& scenario, const eventcam::DvsOptions& dvs, bool with_aps, std::optional<std::int64_t> aps_start_ns)
    : scenario_(scenario), dvs_(dvs), with_aps_(with_aps) {
  const render::CameraModel camera(scenario.bench.camera);
  cosines_ =
      eventcam::chiefRayCosines(camera.width(), camera.height(), camera.fx(), camera.principalPoint().x(), camera.principalPoint().y());
  if (with_aps_ && aps_start_ns) aps_ = std::make_unique<eventcam::ApsRecorder>(scenario.aps, *aps_start_ns);
}

void SensorChain::applyLens(std::vector<float>& cd_m2, int channels) const {
  eventcam::applyOptics(cd_m2, cosines_, scenario_.optics, channels);
}

SensorChain::Sensed SensorChain::sense(const std::vector<float>& luminance_lux, const std::vector<float>& rgb_lux, std::int64_t t_ns) {
  Sensed out;
  dvs_.addFrame(luminance_lux, t_ns);
  out.events = dvs_.takeEvents();
  if (with_aps_) {
    if (!aps_) aps_ = std::make_unique<eventcam::ApsRecorder>(scenario_.aps, t_ns);
    aps_->addSubFrame(scenario_.aps.colour ? rgb_lux : luminance_lux, t_ns);
    out.aps_frames = aps_->takeFrames();
  }
  return out;
}

void SensorChain::writeState(std::ostream& out) const {
  dvs_.writeState(out);
  if (aps_) aps_->writeState(out);
}

void SensorChain::readState(std::istream& in, const std::string& what) {
  if (with_aps_ && !aps_) throw std::logic_error("SensorChain::readState: an APS without a start time");
  dvs_.readState(in, what);
  if (aps_) aps_->readState(in, what);
}

}  // namespace leo::sim
