#pragma once
// Event files. Every writer is atomic (temporary + rename) and every reader rejects truncated or
// corrupt input with the file name and what was wrong.
//   .h5   HDF5 in v2e's layout: dataset "events", N × 4 integers (t_us, x, y, p) with p 1 = ON, 0 = OFF;
//         int64 rather than v2e's uint32 so recordings past 71 minutes do not wrap; beside it, dataset
//         "labels" (N uint8, EventLabel), which v2e's readers pass over (files without it read as signal).
//   .txt  "t x y p" per line, t in seconds with microsecond resolution (rpg / ESIM convention), p 1/0.
//   .npy  NumPy structured array (t_ns <i8, x <u2, y <u2, p i1, label u1): exact, labels included.
//   .aedat4  iniVation DV's AEDAT 4: LZ4-compressed flatbuffer event packets, t in µs, the true
//         sensor size in the header's XML (v2e's writer hard-codes 640 × 480).
//   .bag  ROS 1 bag (format 2.0, LZ4 chunks): dvs_msgs/EventArray messages on /dvs/events as the
//         DAVIS ROS driver publishes them, one per 1/30 s of events, each stamped with its last
//         event's time; t in ns, the sensor size in every message.
// The sensor size is stored where the format has room (HDF5 attributes, a text comment line).
#include <filesystem>
#include <string>

#include "leo/core/time.h"
#include "leo/eventcam/event.h"

namespace leo::eventcam {

// What a reader accepts before it allocates or multiplies: event times as int64 nanoseconds hold
// up to 9.2e9 s (DV's Unix-epoch microseconds are 1.7e9 s today), and a file may not promise more
// events than memory could hold, whatever its header says.
constexpr long long kMaxEventSeconds = 9'000'000'000;
constexpr long long kMaxEventMicroseconds = kMaxEventSeconds * 1'000'000;
constexpr long long kMaxEventNs = kMaxEventMicroseconds * kNsPerMicrosecond;
constexpr unsigned long long kMaxEventsInMemory = 1ull << 31;

struct EventFileInfo {
  int width = 346, height = 260;
};

enum class EventFormat { kHdf5, kText, kNpy, kAedat4, kRosBag };
// By extension: .h5/.hdf5, .txt, .npy, .aedat4, .bag; throws InputError otherwise.
EventFormat eventFormatForPath(const std::filesystem::path& path);

// The bench's topic and frame names, and the driver's batching (its default streaming rate, 30 Hz).
inline constexpr const char* kBagEventTopic = "/dvs/events";
inline constexpr const char* kBagCameraFrame = "camera";
constexpr std::int64_t kBagEventSliceNs = 1'000'000'000 / 30;

void writeEvents(const std::filesystem::path& path, const EventStream& events, const EventFileInfo& info);
// bag_topic: where a .bag holds its events (another format ignores it).
EventStream readEvents(const std::filesystem::path& path, EventFileInfo* info = nullptr, const std::string& bag_topic = kBagEventTopic);

void writeEventsHdf5(const std::filesystem::path& path, const EventStream& events, const EventFileInfo& info);
EventStream readEventsHdf5(const std::filesystem::path& path, EventFileInfo* info);
void writeEventsText(const std::filesystem::path& path, const EventStream& events, const EventFileInfo& info);
EventStream readEventsText(const std::filesystem::path& path, EventFileInfo* info);
void writeEventsNpy(const std::filesystem::path& path, const EventStream& events);
EventStream readEventsNpy(const std::filesystem::path& path);
void writeEventsAedat4(const std::filesystem::path& path, const EventStream& events, const EventFileInfo& info);
EventStream readEventsAedat4(const std::filesystem::path& path, EventFileInfo* info);

void writeEventsBag(const std::filesystem::path& path, const EventStream& events, const EventFileInfo& info);
EventStream readEventsBag(const std::filesystem::path& path, EventFileInfo* info, const std::string& topic = kBagEventTopic);

}  // namespace leo::eventcam
