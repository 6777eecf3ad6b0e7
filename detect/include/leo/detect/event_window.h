#pragma once
// Event windows and their histograms (seed paper, Algorithm 1, step 1): N consecutive events (20,000
// in the seed paper, 35,000 in the follow-up), or a fixed time span with a minimum count; per-pixel
// counts with polarity ignored, or two polarity channels.
#include <cstdint>
#include <vector>

#include "leo/eventcam/event.h"

namespace leo::detect {

struct EventWindowOptions {
  enum class Mode { kCount, kTime };
  Mode mode = Mode::kCount;
  int events_per_window = 20000;
  double window_s = 0.01;  // kTime
  int min_events = 2000;   // kTime: shorter windows are skipped
  void check() const;

  template <class Archive>
  void visit(Archive& a) {
    a.choice("window", mode, {{"events", Mode::kCount}, {"time", Mode::kTime}}, "windows of a number of events, or of a duration");
    a("events_per_window", events_per_window, "`window: events`: events in each window");
    a("window_s", window_s, "`window: time`: each window's duration");
    a("min_events", min_events, "`window: time`: windows with fewer events are skipped");
  }
};

struct EventWindow {
  std::size_t begin = 0, end = 0;  // [begin, end) into the stream
  std::int64_t t_start_ns = 0, t_end_ns = 0;
};

std::vector<EventWindow> splitIntoWindows(const eventcam::EventStream& events, const EventWindowOptions& options);

// width × height floats, row-major; channels = 1 (all events) or 2 (ON then OFF planes).
std::vector<float> eventHistogram(const eventcam::EventStream& events, const EventWindow& window, int width, int height, int channels = 1);

}  // namespace leo::detect
