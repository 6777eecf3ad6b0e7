#pragma once
// The spatio-temporal correlation filter against background activity (Delbruck 2008's background
// activity filter; the k-neighbour form is Guo & Delbruck 2022's STCF; iniVation's DV and libcaer
// run the same test on the camera's stream): an event passes when at least min_neighbours of its
// 8 neighbours fired within correlation_s before it. A moving edge fires neighbouring pixels
// microseconds to milliseconds apart and passes; shot noise and leak events, independent from pixel
// to pixel, pass only by chance. For independent Poisson noise at r per pixel, an event passes
// with probability P(Binomial(8, 1 - e^(-r τ)) >= k): at the measured DAVIS346's 10 Hz and τ = 5 ms,
// 33 % for k = 1 and 6 % for k = 2.
#include <cstdint>
#include <vector>

#include "leo/eventcam/event.h"

namespace leo::detect {

struct BackgroundActivityFilterOptions {
  bool enabled = false;
  double correlation_s = 0.005;  // τ
  int min_neighbours = 2;        // k, of the 8
  void check() const;

  template <class Archive>
  void visit(Archive& a) {
    a("enabled", enabled, "drop events that no neighbouring pixel's recent events support, before the windows are cut");
    a("correlation_s", correlation_s, "how recent a neighbour's event must be to support one");
    a("min_neighbours", min_neighbours, "how many of the 8 neighbours must support an event (1: the classic filter)");
  }
};

// How many events of each label (eventcam::EventLabel) went in and came out.
struct BackgroundActivityFilterCounts {
  static constexpr int kLabels = static_cast<int>(eventcam::EventLabel::kHot) + 1;
  std::int64_t in[kLabels] = {}, out[kLabels] = {};
};

// The events of a time-ordered stream that pass, in their order; events outside the width × height
// sensor have no neighbours and are dropped. counts, when given, are filled.
eventcam::EventStream filterBackgroundActivity(const eventcam::EventStream& events, int width, int height,
                                               const BackgroundActivityFilterOptions& options,
                                               BackgroundActivityFilterCounts* counts = nullptr);

// The pass probability above, for noise alone at rate_hz per pixel (interior pixels, stationary).
double backgroundActivityPassProbability(double rate_hz, const BackgroundActivityFilterOptions& options);

}  // namespace leo::detect
