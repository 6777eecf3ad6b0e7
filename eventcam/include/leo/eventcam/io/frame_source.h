#pragma once
// Where `leosim events` gets its frames: anything a v2e user has. A folder of images (EXR with any
// channels, PNG or TIFF at 8 or 16 bits) indexed by timestamps.csv (a run's own frames/ has one) or
// spaced by --fps, or a video file read through OpenCV. Frames come out in order, each as its time
// and a decode step that a caller may run on another thread: reading a file or converting a video
// frame is the slow part, and the emulator needs the frames in order, so decoding runs ahead in
// parallel (sim/run/frames_to_events.h) while the emulator stays serial.
//
// Units: float images (EXR, float TIFF) hold luminance in cd/m². Integer images hold counts:
// 16-bit counts are linear; 8-bit counts (and video) are sRGB-encoded unless `linear`, decoded to
// linear counts 0..255 first. Either way one linear count is cd_m2_per_count cd/m².
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace leo::eventcam {

struct FrameSourceOptions {
  int width = 346, height = 260;  // the sensor's
  // The EXR/TIFF channel holding luminance; empty: Y, else luminance from R G B, else the only one.
  std::string channel;
  double cd_m2_per_count = 1.0;
  bool linear = false;  // 8-bit images and video: counts are linear, not sRGB
  // A folder without timestamps.csv, or a video whose container times are to be ignored: frame k at
  // k / fps. 0: a folder needs timestamps.csv, a video uses its own frame times.
  double fps = 0.0;
  // The input is slowed down by this factor (v2e's --input_slowmotion_factor): its times are
  // divided by it.
  double slowmotion_factor = 1.0;
  // Frames of another size are resized to the sensor's (area averaging) instead of rejected.
  bool resize = false;
  bool colour = false;  // also decode linear RGB (for colour APS frames)
  void check() const;
};

struct DecodedFrame {
  std::vector<float> luminance_cd_m2;  // width × height
  std::vector<float> rgb;              // 3 per pixel when FrameSourceOptions::colour, else empty
};

struct PendingFrame {
  std::size_t index = 0;
  double t_s = 0.0;
  std::string name;                      // the file, or "VIDEO frame N", for messages
  std::function<DecodedFrame()> decode;  // may run on any thread; throws InputError naming the frame
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Called from one thread at a time, in order: the next frame, or nothing at the end.
  virtual std::optional<PendingFrame> next() = 0;
  // How many frames to expect (a video's container count may be an estimate), for progress.
  virtual std::size_t expectedFrames() const = 0;
  // "307 frames from DIR/timestamps.csv", for the summary line.
  virtual std::string description() const = 0;
};

// A folder (with or without timestamps.csv), a video file (.mp4, .avi, .mov, .mkv, .webm, .m4v,
// .mpg) or a ROS bag (.bag: its /dvs/image_raw). Throws InputError naming the path for anything it
// cannot read.
std::unique_ptr<FrameSource> openFrameSource(const std::filesystem::path& path, const FrameSourceOptions& options);
// A bag's sensor_msgs/Image frames on topic, timed from the first one's stamp; their pixels are
// linear counts (the APS's raw values), cd_m2_per_count cd/m² each.
std::unique_ptr<FrameSource> openBagFrameSource(const std::filesystem::path& path, const std::string& topic,
                                                const FrameSourceOptions& options);

// One image file as a frame (exposed for tests and for callers holding their own file lists).
DecodedFrame decodeImageFile(const std::filesystem::path& file, const FrameSourceOptions& options);

}  // namespace leo::eventcam
