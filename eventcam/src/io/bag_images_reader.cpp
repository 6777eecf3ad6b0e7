// A bag's APS images, read in the child (bag_readers_in_process.h): each checked for its layout
// and handed to the parent as its stamp, its size and layout, and its rows without their padding.
#include <sensor_msgs/Image.h>

#include <fmt/format.h>

#include <cstdint>
#include <string>

#include "bag_messages.h"
#include "bag_readers_in_process.h"
#include "leo/core/error.h"

namespace leo::eventcam {
namespace {

// Encodings the DAVIS driver and image pipelines write; anything else is refused by name.
bool layoutOf(const std::string& encoding, int& channels, int& bytes) {
  if (encoding == "mono8") return channels = 1, bytes = 1, true;
  if (encoding == "mono16") return channels = 1, bytes = 2, true;
  if (encoding == "rgb8" || encoding == "bgr8") return channels = 3, bytes = 1, true;
  if (encoding == "rgb16" || encoding == "bgr16") return channels = 3, bytes = 2, true;
  return false;
}

}  // namespace

std::string readImagesBagInThisProcess(const std::filesystem::path& path, const std::string& topic) {
  std::string out;
  forEachBagMessage<sensor_msgs::Image>(path, topic, "sensor_msgs/Image", [&out](const sensor_msgs::Image& msg, const std::string& where) {
    int channels = 0, bytes = 0;
    if (!layoutOf(msg.encoding, channels, bytes))
      throw InputError(fmt::format("{}: encoding '{}' (expected mono8, mono16, rgb8, bgr8, rgb16 or bgr16)", where, msg.encoding));
    const std::size_t row = static_cast<std::size_t>(msg.width) * static_cast<std::size_t>(channels * bytes);
    if (msg.width == 0 || msg.height == 0 || msg.step < row || msg.data.size() < static_cast<std::size_t>(msg.step) * msg.height)
      throw InputError(fmt::format("{}: {} × {} {} needs {} bytes a row, the message has step {} and {} bytes", where, msg.width,
                                   msg.height, msg.encoding, row, msg.step, msg.data.size()));
    if (bytes == 2 && msg.is_bigendian) throw InputError(where + ": big-endian 16-bit pixels (expected little-endian)");
    const auto t_ns = static_cast<std::int64_t>(msg.header.stamp.toNSec());
    const std::int32_t header[5] = {static_cast<std::int32_t>(msg.width), static_cast<std::int32_t>(msg.height), channels, bytes,
                                    msg.encoding[0] == 'b' ? 1 : 0};
    out.append(reinterpret_cast<const char*>(&t_ns), sizeof t_ns);
    out.append(reinterpret_cast<const char*>(header), sizeof header);
    for (std::uint32_t y = 0; y < msg.height; ++y)
      out.append(reinterpret_cast<const char*>(msg.data.data()) + static_cast<std::size_t>(y) * msg.step, row);
    return t_ns;
  });
  return out;
}

}  // namespace leo::eventcam
