#include "leo/eventcam/io/event_files.h"

#include <algorithm>
#include <cctype>

#include "leo/core/error.h"

namespace leo::eventcam {

EventFormat eventFormatForPath(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".h5" || ext == ".hdf5") return EventFormat::kHdf5;
  if (ext == ".txt") return EventFormat::kText;
  if (ext == ".npy") return EventFormat::kNpy;
  if (ext == ".aedat4") return EventFormat::kAedat4;
  throw InputError(path.string() + ": unknown event file type '" + ext + "' (expected .h5, .hdf5, .txt, .npy or .aedat4)");
}

void writeEvents(const std::filesystem::path& path, const EventStream& events, const EventFileInfo& info) {
  switch (eventFormatForPath(path)) {
    case EventFormat::kHdf5: return writeEventsHdf5(path, events, info);
    case EventFormat::kText: return writeEventsText(path, events, info);
    case EventFormat::kNpy: return writeEventsNpy(path, events);
    case EventFormat::kAedat4: return writeEventsAedat4(path, events, info);
  }
}

EventStream readEvents(const std::filesystem::path& path, EventFileInfo* info) {
  if (!std::filesystem::exists(path)) throw InputError(path.string() + ": no such event file");
  switch (eventFormatForPath(path)) {
    case EventFormat::kHdf5: return readEventsHdf5(path, info);
    case EventFormat::kText: return readEventsText(path, info);
    case EventFormat::kNpy: return readEventsNpy(path);
    case EventFormat::kAedat4: return readEventsAedat4(path, info);
  }
  return {};
}

}  // namespace leo::eventcam
