// Reading the bench's robot states (joint states, transforms) from a bag: ROS's library in a child process (isolated_reader.h),
// the states sent back to the parent as plain bytes.
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/JointState.h>
#include <tf2_msgs/TFMessage.h>

#include <fmt/format.h>

#include <cstring>
#include <functional>
#include <new>
#include <stdexcept>

#include "isolated_reader.h"
#include "leo/core/error.h"
#include "leo/eventcam/io/bench_bag.h"

namespace leo::eventcam {
namespace {

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <class T>
T take(const std::string& in, size_t& at) {
  T v;
  if (at + sizeof v > in.size()) throw std::logic_error("bench bag reader: the child's reply is short");
  std::memcpy(&v, in.data() + at, sizeof v);
  at += sizeof v;
  return v;
}

void putString(std::string& out, const std::string& s) {
  put(out, static_cast<std::uint32_t>(s.size()));
  out += s;
}

std::string takeString(const std::string& in, size_t& at) {
  const auto len = take<std::uint32_t>(in, at);
  if (at + len > in.size()) throw std::logic_error("bench bag reader: the child's reply is short");
  std::string s = in.substr(at, len);
  at += len;
  return s;
}

// In the child: every message of type Message on the topic, in order, serialised by `serialise`
// (which returns the message's stamp), with the checks every bench-bag reader makes.
template <class Message, class Serialise>
std::string readInThisProcess(const std::filesystem::path& path, const std::string& topic, const char* type, Serialise&& serialise) {
  std::string out;
  try {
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
      const std::int64_t t_ns = serialise(*msg, where, out);
      if (t_ns <= last_ns) throw InputError(fmt::format("{}: stamp {} ns is not after the previous message's {} ns", where, t_ns, last_ns));
      last_ns = t_ns;
      ++k;
    }
  } catch (const rosbag::BagException& e) {
    throw InputError(fmt::format("{}: not a readable ROS bag: {}", path.string(), e.what()));
  } catch (const ros::Exception& e) {
    throw InputError(fmt::format("{}: a message on '{}' does not decode: {}", path.string(), topic, e.what()));
  } catch (const std::length_error& e) {
    throw InputError(fmt::format("{}: a record's length is past what the file holds ({})", path.string(), e.what()));
  } catch (const std::bad_alloc&) {
    throw InputError(fmt::format("{}: a record asks for more memory than the file could fill", path.string()));
  }
  return out;
}

std::string readIsolated(const std::filesystem::path& path, const std::function<std::string()>& read) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path.string() + ": no such bag");
  IsolationLimits limits;
  std::error_code ec;
  const auto file_bytes = static_cast<std::size_t>(std::filesystem::file_size(path, ec));
  limits.memory_bytes = (std::size_t{512} << 20) + (ec ? 0 : 8 * file_bytes);
  return runIsolated(read, limits, path.string()).returned;
}

}  // namespace

std::vector<BagJointState> readJointStatesBag(const std::filesystem::path& path, const std::string& topic) {
  const std::string reply = readIsolated(path, [&] {
    return readInThisProcess<sensor_msgs::JointState>(
        path, topic, "sensor_msgs/JointState", [](const sensor_msgs::JointState& msg, const std::string& where, std::string& out) {
          const auto t_ns = static_cast<std::int64_t>(msg.header.stamp.toNSec());
          if (msg.position.size() != msg.name.size())
            throw InputError(
                fmt::format("{} at {} ns: {} positions for {} joint names", where, t_ns, msg.position.size(), msg.name.size()));
          put(out, t_ns);
          put(out, static_cast<std::uint32_t>(msg.name.size()));
          for (size_t j = 0; j < msg.name.size(); ++j) putString(out, msg.name[j]), put(out, msg.position[j]);
          return t_ns;
        });
  });
  std::vector<BagJointState> states;
  for (size_t at = 0; at < reply.size();) {
    BagJointState s;
    s.t_ns = take<std::int64_t>(reply, at);
    const auto n = take<std::uint32_t>(reply, at);
    for (std::uint32_t j = 0; j < n; ++j) s.names.push_back(takeString(reply, at)), s.position_rad.push_back(take<double>(reply, at));
    states.push_back(std::move(s));
  }
  return states;
}

std::vector<BagTransformMessage> readTransformsBag(const std::filesystem::path& path, const std::string& topic) {
  const std::string reply = readIsolated(path, [&] {
    return readInThisProcess<tf2_msgs::TFMessage>(
        path, topic, "tf2_msgs/TFMessage", [](const tf2_msgs::TFMessage& msg, const std::string& where, std::string& out) {
          if (msg.transforms.empty()) throw InputError(where + ": a TFMessage without transforms");
          const auto t_ns = static_cast<std::int64_t>(msg.transforms.front().header.stamp.toNSec());
          put(out, t_ns);
          put(out, static_cast<std::uint32_t>(msg.transforms.size()));
          for (const auto& t : msg.transforms) {
            putString(out, t.header.frame_id), putString(out, t.child_frame_id);
            const auto& p = t.transform.translation;
            const auto& q = t.transform.rotation;
            for (const double v : {p.x, p.y, p.z, q.w, q.x, q.y, q.z}) put(out, v);
          }
          return t_ns;
        });
  });
  std::vector<BagTransformMessage> messages;
  for (size_t at = 0; at < reply.size();) {
    BagTransformMessage m;
    m.t_ns = take<std::int64_t>(reply, at);
    const auto n = take<std::uint32_t>(reply, at);
    for (std::uint32_t j = 0; j < n; ++j) {
      BagTransform t;
      t.parent = takeString(reply, at), t.child = takeString(reply, at);
      for (double& v : t.parent_from_child.translation_m) v = take<double>(reply, at);
      for (double& v : t.parent_from_child.rotation_wxyz) v = take<double>(reply, at);
      m.transforms.push_back(std::move(t));
    }
    messages.push_back(std::move(m));
  }
  return messages;
}

}  // namespace leo::eventcam
