#pragma once
// What every reader of a bag's messages shares (events, joint states, transforms, images): ROS's
// library's exceptions as one-line InputErrors, the messages of one topic checked for their type
// and their order, and the read run in a child process (isolated_reader.h), since ROS's library
// trusts a file's lengths and offsets.
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <new>
#include <stdexcept>
#include <string>

#include "isolated_reader.h"
#include "leo/core/error.h"

namespace leo::eventcam {

// Runs read(), turning what ROS's library throws at a malformed bag into an InputError naming it.
template <class Read>
auto translatingBagErrors(const std::filesystem::path& path, const std::string& topic, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const rosbag::BagException& e) {
    throw InputError(fmt::format("{}: not a readable ROS bag: {}", path.string(), e.what()));
  } catch (const ros::Exception& e) {
    throw InputError(fmt::format("{}: a message on '{}' does not decode: {}", path.string(), topic, e.what()));
  } catch (const std::length_error& e) {
    throw InputError(fmt::format("{}: a record's length is past what the file holds ({})", path.string(), e.what()));
  } catch (const std::bad_alloc&) {
    throw InputError(fmt::format("{}: a record asks for more memory than the file could fill", path.string()));
  }
}

// A record whose stated length is not its message's: ROS's library deserialises from the record's
// start within the length the record claims, so a corrupt length reads past the message (and
// its chunk) into whatever follows.
template <class Message>
void checkRecordLength(const rosbag::MessageInstance& m, const Message& msg, const std::string& where) {
  const std::uint32_t message_bytes = ros::serialization::serializationLength(msg);
  if (m.size() != message_bytes)
    throw InputError(fmt::format("{}: the record says {} bytes, its {} message is {} bytes (a corrupt record length)", where, m.size(),
                                 m.getDataType(), message_bytes));
}

// Every message of type Message on the topic, in bag order, handed to each(msg, where) (where:
// "FILE: TOPIC[k]", for its errors), which returns the message's stamp: stamps must increase.
// InputError for no messages on the topic, or a message of another type (named with its MD5).
template <class Message, class Each>
void forEachBagMessage(const std::filesystem::path& path, const std::string& topic, const char* type, Each&& each) {
  translatingBagErrors(path, topic, [&] {
    rosbag::Bag bag(path.string(), rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(topic));
    if (view.size() == 0) throw InputError(fmt::format("{}: no messages on topic '{}' (expected {} there)", path.string(), topic, type));
    std::int64_t last_ns = -1;
    std::uint64_t k = 0;
    for (const rosbag::MessageInstance& m : view) {
      heartbeat();
      const typename Message::ConstPtr msg = m.instantiate<Message>();
      if (!msg)
        throw InputError(fmt::format("{}: topic '{}' holds {} [{}]: expected {} [{}]", path.string(), topic, m.getDataType(), m.getMD5Sum(),
                                     type, ros::message_traits::MD5Sum<Message>::value()));
      const std::string where = fmt::format("{}: {}[{}]", path.string(), topic, k);
      checkRecordLength(m, *msg, where);
      const std::int64_t t_ns = each(*msg, where);
      if (t_ns <= last_ns) throw InputError(fmt::format("{}: stamp {} ns is not after the previous message's {} ns", where, t_ns, last_ns));
      last_ns = t_ns;
      ++k;
    }
  });
}

// A reading child's limits: room for one message and the bag's chunks (LZ4 packs 8-fold).
inline IsolationLimits bagReadingLimits(const std::filesystem::path& path) {
  if (std::filesystem::is_directory(path)) throw InputError(path.string() + ": a folder, not a bag");
  if (!std::filesystem::is_regular_file(path)) throw InputError(path.string() + ": no such bag");
  IsolationLimits limits;
  std::error_code ec;
  const auto file_bytes = static_cast<std::size_t>(std::filesystem::file_size(path, ec));
  limits.memory_bytes = (std::size_t{512} << 20) + (ec ? 0 : 8 * file_bytes);
  limits.library = "ROS's bag library";
  return limits;
}

// read() in a child (bagReadingLimits); what it returns comes back.
inline std::string readBagIsolated(const std::filesystem::path& path, const std::function<std::string()>& read) {
  return runIsolated(read, bagReadingLimits(path), path.string()).returned;
}

}  // namespace leo::eventcam
