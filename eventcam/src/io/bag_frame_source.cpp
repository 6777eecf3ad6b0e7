// A bag's APS images (/dvs/image_raw, sensor_msgs/Image) as a frame source for `leosim events`: the
// images read by ROS's library in a child process (bag_images_reader.cpp), decoded in the parent.
// Their pixels are the sensor's raw counts, linear whatever their depth (the driver publishes the
// ADC's values, not a display encoding); one count is cd_m2_per_count cd/m², as for 16-bit files.
#include <fmt/format.h>

#include <cstring>

#include "bag_messages.h"
#include "bag_readers_in_process.h"
#include "frame_pixels.h"
#include "leo/core/error.h"
#include "leo/core/time.h"
#include "leo/eventcam/io/bench_bag.h"
#include "leo/eventcam/io/frame_source.h"

namespace leo::eventcam {
namespace {

struct BagImage {
  std::int64_t t_ns = 0;
  int width = 0, height = 0, channels = 1, bytes_per_channel = 1;
  std::string data;  // row-major, little-endian
};

DecodedFrame decodeBagImage(const BagImage& im, bool bgr, const FrameSourceOptions& o, const std::string& what) {
  const std::size_t n = static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height);
  auto count = [&](std::size_t i) -> float {
    if (im.bytes_per_channel == 1) return static_cast<float>(static_cast<unsigned char>(im.data[i]));
    return static_cast<float>(static_cast<unsigned char>(im.data[2 * i]) | (static_cast<unsigned char>(im.data[2 * i + 1]) << 8));
  };
  const auto scale = static_cast<float>(o.cd_m2_per_count);
  DecodedFrame f;
  f.luminance_cd_m2.resize(n);
  if (o.colour) f.rgb.resize(3 * n);
  for (std::size_t p = 0; p < n; ++p) {
    float r = 0, g = 0, b = 0;
    if (im.channels == 1) {
      r = g = b = count(p) * scale;
    } else {
      r = count(3 * p + (bgr ? 2 : 0)) * scale, g = count(3 * p + 1) * scale, b = count(3 * p + (bgr ? 0 : 2)) * scale;
    }
    f.luminance_cd_m2[p] = im.channels == 1 ? r : luminanceOfLinearRgb(r, g, b);
    if (o.colour) f.rgb[3 * p] = r, f.rgb[3 * p + 1] = g, f.rgb[3 * p + 2] = b;
  }
  return fitToSensor(std::move(f), im.width, im.height, o, what);
}

class BagFrameSource : public FrameSource {
 public:
  BagFrameSource(const std::filesystem::path& path, const std::string& topic, const FrameSourceOptions& o) : path_(path), o_(o) {
    const std::string reply = readBagIsolated(path, [&] { return readImagesBagInThisProcess(path, topic); });
    for (std::size_t at = 0; at < reply.size();) {
      BagImage im;
      std::int32_t header[5];
      std::memcpy(&im.t_ns, reply.data() + at, sizeof im.t_ns);
      std::memcpy(header, reply.data() + at + sizeof im.t_ns, sizeof header);
      at += sizeof im.t_ns + sizeof header;
      im.width = header[0], im.height = header[1], im.channels = header[2], im.bytes_per_channel = header[3];
      const std::size_t size = static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height) *
                               static_cast<std::size_t>(im.channels * im.bytes_per_channel);
      im.data = reply.substr(at, size);
      at += size;
      bgr_.push_back(header[4] == 1);
      images_.push_back(std::move(im));
    }
    description_ = fmt::format("{} APS frames from {}:{}", images_.size(), path.string(), topic);
  }

  std::optional<PendingFrame> next() override {
    if (next_ >= images_.size()) return std::nullopt;
    const std::size_t k = next_++;
    PendingFrame f;
    f.index = k;
    // Counted from the first frame: a recording's stamps are wall-clock times.
    f.t_s = nsToSeconds(images_[k].t_ns - images_.front().t_ns) / o_.slowmotion_factor;
    f.name = fmt::format("{} image {}", path_.string(), k);
    f.decode = [this, k, name = f.name] { return decodeBagImage(images_[k], bgr_[k], o_, name); };
    return f;
  }
  std::size_t expectedFrames() const override { return images_.size(); }
  std::string description() const override { return description_; }

 private:
  std::filesystem::path path_;
  FrameSourceOptions o_;
  std::vector<BagImage> images_;
  std::vector<bool> bgr_;
  std::size_t next_ = 0;
  std::string description_;
};

}  // namespace

std::unique_ptr<FrameSource> openBagFrameSource(const std::filesystem::path& path, const std::string& topic, const FrameSourceOptions& o) {
  return std::make_unique<BagFrameSource>(path, topic, o);
}

}  // namespace leo::eventcam
