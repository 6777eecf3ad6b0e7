// ROS 1 bags (format 2.0) through ROS's own bag library (librosbag-storage-dev): events on
// /dvs/events as dvs_msgs/EventArray, the DAVIS ROS driver's message, so that a bag leosim writes
// replays into the bench's ROS pipelines, and a bag the bench recorded reads as any event file.
// Written by ROS's library rather than by hand (bench_bag.cpp): it is what rosbag, rqt_bag and the
// bench's scripts read, chunks, indexes and compression included.
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <algorithm>
#include <cstring>
#include <new>
#include <stdexcept>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "dvs_msgs/EventArray.h"
#include "leo/core/atomic_file.h"
#include "leo/core/error.h"
#include "bag_messages.h"
#include "bag_readers_in_process.h"
#include "isolated_reader.h"
#include "leo/eventcam/io/bench_bag.h"
#include "leo/eventcam/io/event_files.h"

namespace leo::eventcam {

void writeEventsBag(const std::filesystem::path& path, const EventStream& events, const EventFileInfo& info) {
  BenchBagWriter bag(path);
  bag.events(events, info);
  bag.close();
}

// In the reading child (or the fuzz target's server): every event streamed to the parent, a
// heartbeat a message; returns the sensor size. ROS's bag library trusts a file's lengths and
// offsets, so it runs where a corrupt bag can only kill the child.
EventFileInfo readEventsBagInThisProcess(const std::filesystem::path& path, const std::string& topic) {
  EventFileInfo size{0, 0};
  translatingBagErrors(path, topic, [&] {
    rosbag::Bag bag(path.string(), rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(topic));
    if (view.size() == 0)
      throw InputError(fmt::format("{}: no messages on topic '{}' (expected dvs_msgs/EventArray events there)", path.string(), topic));
    std::vector<Event> batch;
    std::uint64_t k = 0;
    for (const rosbag::MessageInstance& m : view) {
      heartbeat();
      const dvs_msgs::EventArray::ConstPtr msg = m.instantiate<dvs_msgs::EventArray>();
      if (!msg)
        throw InputError(fmt::format("{}: topic '{}' holds {} [{}]: expected dvs_msgs/EventArray [{}]", path.string(), topic,
                                     m.getDataType(), m.getMD5Sum(), ros::message_traits::MD5Sum<dvs_msgs::EventArray>::value()));
      checkRecordLength(m, *msg, fmt::format("{}: {}[{}]", path.string(), topic, k++));
      if (size.width == 0) size = {static_cast<int>(msg->width), static_cast<int>(msg->height)};
      batch.clear();
      for (const dvs_msgs::Event& e : msg->events) {
        if (e.x >= msg->width || e.y >= msg->height)
          throw InputError(
              fmt::format("{}: event at ({}, {}) outside its {} × {} array", path.string(), e.x, e.y, msg->width, msg->height));
        Event out;
        out.t_ns = static_cast<std::int64_t>(e.ts.toNSec());
        out.x = e.x, out.y = e.y, out.polarity = e.polarity ? 1 : -1;
        batch.push_back(out);
      }
      if (!batch.empty()) sendToParent(batch.data(), batch.size() * sizeof(Event));
    }
  });
  return size;
}

EventStream readEventsBag(const std::filesystem::path& path, EventFileInfo* info, const std::string& topic) {
  // The child holds one message's events and a chunk at a time.
  return readEventsIsolated([&] { return readEventsBagInThisProcess(path, topic); }, bagReadingLimits(path), path.string(), info);
}

}  // namespace leo::eventcam
