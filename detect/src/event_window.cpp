#include "leo/detect/event_window.h"

#include <fmt/format.h>

#include "leo/core/error.h"
#include "leo/core/time.h"

namespace leo::detect {

void EventWindowOptions::check() const {
  if (events_per_window < 10) throw OptionError("events_per_window", "an integer >= 10", std::to_string(events_per_window));
  if (!(window_s > 0.0)) throw OptionError("window_s", "a number > 0", fmt::format("{}", window_s));
  if (min_events < 0) throw OptionError("min_events", "an integer >= 0", std::to_string(min_events));
}

std::vector<EventWindow> splitIntoWindows(const eventcam::EventStream& events, const EventWindowOptions& o) {
  o.check();
  std::vector<EventWindow> windows;
  if (events.empty()) return windows;
  if (o.mode == EventWindowOptions::Mode::kCount) {
    const auto n = static_cast<std::size_t>(o.events_per_window);
    for (std::size_t b = 0; b + n <= events.size(); b += n) windows.push_back({b, b + n, events[b].t_ns, events[b + n - 1].t_ns});
    return windows;
  }
  const auto span = static_cast<std::int64_t>(o.window_s * kNsPerSecond);
  std::size_t b = 0;
  for (std::int64_t t0 = events.front().t_ns; b < events.size(); t0 += span) {
    std::size_t e = b;
    while (e < events.size() && events[e].t_ns < t0 + span) ++e;
    if (e - b >= static_cast<std::size_t>(o.min_events)) windows.push_back({b, e, t0, t0 + span});
    b = e;
  }
  return windows;
}

std::vector<float> eventHistogram(const eventcam::EventStream& events, const EventWindow& w, int width, int height, int channels) {
  if (channels != 1 && channels != 2) throw OptionError("channels", "1 or 2", std::to_string(channels));
  const std::size_t plane = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::vector<float> h(plane * static_cast<std::size_t>(channels), 0.0f);
  for (std::size_t i = w.begin; i < w.end; ++i) {
    const auto& e = events[i];
    if (e.x >= width || e.y >= height) continue;
    const std::size_t c = channels == 2 && e.polarity < 0 ? 1 : 0;
    h[c * plane + static_cast<std::size_t>(e.y) * static_cast<std::size_t>(width) + e.x] += 1.0f;
  }
  return h;
}

}  // namespace leo::detect
