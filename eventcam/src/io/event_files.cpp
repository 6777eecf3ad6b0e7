#include "leo/eventcam/io/event_files.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "leo/core/error.h"
#include "leo/core/time.h"

namespace leo::eventcam {

EventFormat eventFormatForPath(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".h5" || ext == ".hdf5") return EventFormat::kHdf5;
  if (ext == ".txt") return EventFormat::kText;
  if (ext == ".npy") return EventFormat::kNpy;
  if (ext == ".aedat4") return EventFormat::kAedat4;
  if (ext == ".bag") return EventFormat::kRosBag;
  throw InputError(path.string() + ": unknown event file type '" + ext + "' (expected .h5, .hdf5, .txt, .npy, .aedat4 or .bag)");
}

void writeEvents(const std::filesystem::path& path, const EventStream& events, const EventFileInfo& info) {
  switch (eventFormatForPath(path)) {
    case EventFormat::kHdf5: return writeEventsHdf5(path, events, info);
    case EventFormat::kText: return writeEventsText(path, events, info);
    case EventFormat::kNpy: return writeEventsNpy(path, events);
    case EventFormat::kAedat4: return writeEventsAedat4(path, events, info);
    case EventFormat::kRosBag: return writeEventsBag(path, events, info);
  }
}

namespace {
EventStream readAnyFormat(const std::filesystem::path& path, EventFileInfo* info, const std::string& bag_topic) {
  switch (eventFormatForPath(path)) {
    case EventFormat::kHdf5: return readEventsHdf5(path, info);
    case EventFormat::kText: return readEventsText(path, info);
    case EventFormat::kNpy: return readEventsNpy(path);
    case EventFormat::kAedat4: return readEventsAedat4(path, info);
    case EventFormat::kRosBag: return readEventsBag(path, info, bag_topic);
  }
  return {};
}
}  // namespace

EventStream readEvents(const std::filesystem::path& path, EventFileInfo* info, const std::string& bag_topic) {
  if (!std::filesystem::exists(path)) throw InputError(path.string() + ": no such event file");
  EventStream events = readAnyFormat(path, info, bag_topic);
  // Windows, histograms and the sensor's own streams all take time order for granted.
  for (size_t i = 1; i < events.size(); ++i)
    if (events[i].t_ns < events[i - 1].t_ns)
      throw InputError(fmt::format("{}: event {} (t = {} s) comes before event {} (t = {} s): expected events in time order", path.string(),
                                   i + 1, nsToSeconds(events[i].t_ns), i, nsToSeconds(events[i - 1].t_ns)));
  return events;
}

}  // namespace leo::eventcam
