// Reading the bench's robot states (joint states, transforms) from a bag: ROS's library in a child process (isolated_reader.h),
// the states sent back to the parent as plain bytes.
#include <sensor_msgs/JointState.h>
#include <tf2_msgs/TFMessage.h>

#include <fmt/format.h>

#include <cstring>
#include <functional>
#include <new>
#include <stdexcept>

#include "bag_messages.h"
#include "bag_readers_in_process.h"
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

}  // namespace

std::string readJointStatesBagInThisProcess(const std::filesystem::path& path, const std::string& topic) {
  std::string out;
  forEachBagMessage<sensor_msgs::JointState>(
      path, topic, "sensor_msgs/JointState", [&out](const sensor_msgs::JointState& msg, const std::string& where) {
        const auto t_ns = static_cast<std::int64_t>(msg.header.stamp.toNSec());
        if (msg.position.size() != msg.name.size())
          throw InputError(fmt::format("{} at {} ns: {} positions for {} joint names", where, t_ns, msg.position.size(), msg.name.size()));
        put(out, t_ns);
        put(out, static_cast<std::uint32_t>(msg.name.size()));
        for (size_t j = 0; j < msg.name.size(); ++j) putString(out, msg.name[j]), put(out, msg.position[j]);
        return t_ns;
      });
  return out;
}

std::string readTransformsBagInThisProcess(const std::filesystem::path& path, const std::string& topic) {
  std::string out;
  forEachBagMessage<tf2_msgs::TFMessage>(path, topic, "tf2_msgs/TFMessage",
                                         [&out](const tf2_msgs::TFMessage& msg, const std::string& where) {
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
  return out;
}

std::vector<BagJointState> readJointStatesBag(const std::filesystem::path& path, const std::string& topic) {
  const std::string reply = readBagIsolated(path, [&] { return readJointStatesBagInThisProcess(path, topic); });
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
  const std::string reply = readBagIsolated(path, [&] { return readTransformsBagInThisProcess(path, topic); });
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
