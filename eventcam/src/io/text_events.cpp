#include <fmt/format.h>

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "leo/core/atomic_file.h"
#include "leo/core/error.h"
#include "leo/core/time.h"
#include "leo/eventcam/io/event_files.h"

namespace leo::eventcam {

void writeEventsText(const std::filesystem::path& path, const EventStream& events, const EventFileInfo& info) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "# leosim events: t_s x y p (p 1 = ON, 0 = OFF); sensor " << info.width << " x " << info.height << "\n";
    char line[64];
    for (const Event& e : events) {
      // Microseconds, rounded; integer arithmetic so 1e6 events print in well under a second.
      const std::int64_t us = nsToNearestMicroseconds(e.t_ns);
      const int n = std::snprintf(line, sizeof line, "%" PRId64 ".%06" PRId64 " %u %u %d\n", us / 1000000, us % 1000000,
                                  static_cast<unsigned>(e.x), static_cast<unsigned>(e.y), e.polarity > 0 ? 1 : 0);
      out.write(line, n);
    }
  });
}

EventStream readEventsText(const std::filesystem::path& path, EventFileInfo* info) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open event file");
  EventStream events;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    if (line[0] == '#') {
      int w = 0, h = 0;
      const auto at = line.find("sensor ");
      if (info && at != std::string::npos && std::sscanf(line.c_str() + at, "sensor %d x %d", &w, &h) == 2)
        info->width = w, info->height = h;
      continue;
    }
    long long sec = 0, usec = 0;
    unsigned x = 0, y = 0;
    int p = 0, frac_begin = 0, frac_end = 0, consumed = 0;
    if (std::sscanf(line.c_str(), "%lld.%n%lld%n %u %u %d%n", &sec, &frac_begin, &usec, &frac_end, &x, &y, &p, &consumed) != 5 ||
        consumed != static_cast<int>(line.size()) || frac_end - frac_begin != 6 || sec < 0 || sec > kMaxEventSeconds || usec < 0 ||
        (p != 0 && p != 1) || x > 65535 || y > 65535)
      throw InputError(fmt::format("{}:{}: expected 't_s x y p' with t in seconds (6 decimals), p 0 or 1, got '{}'", path.string(), line_no,
                                   line.substr(0, 60)));
    events.push_back({microsecondsToNs(sec * 1'000'000 + usec), static_cast<std::uint16_t>(x), static_cast<std::uint16_t>(y),
                      static_cast<std::int8_t>(p ? 1 : -1), EventLabel::kSignal});
  }
  return events;
}

}  // namespace leo::eventcam
