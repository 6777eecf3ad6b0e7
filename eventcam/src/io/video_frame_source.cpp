#include "media_frame_decoders.h"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "frame_pixels.h"
#include "leo/core/error.h"
#include "leo/core/quiet_stderr.h"

namespace leo::eventcam {
namespace {

class VideoSource : public FrameSource {
 public:
  VideoSource(const std::filesystem::path& path, const FrameSourceOptions& o)
      : path_(path.string()), options_(o), table_(std::make_shared<const std::vector<float>>(eightBitTable(o))) {
    bool opened = false;
    {
      const QuietStderr quiet;  // FFmpeg's own account of a broken file; ours follows
      opened = capture_.open(path_, cv::CAP_FFMPEG) && capture_.isOpened();
    }
    if (!opened)
      throw InputError(
          path_ +
          ": cannot open the video (OpenCV's FFmpeg backend does not read it; convert it with ffmpeg, or export its frames as images)");
    container_fps_ = capture_.get(cv::CAP_PROP_FPS);
    const double count = capture_.get(cv::CAP_PROP_FRAME_COUNT);
    expected_ = count > 0.0 && std::isfinite(count) ? static_cast<std::size_t>(count) : 0;
  }

  std::optional<PendingFrame> next() override {
    auto frame = std::make_shared<cv::Mat>();
    if (!capture_.read(*frame) || frame->empty()) {
      if (index_ < 2) throw InputError(fmt::format("{}: expected at least 2 frames, decoded {}", path_, index_));
      return std::nullopt;
    }
    if (frame->type() != CV_8UC3)
      throw InputError(fmt::format("{}: frame {}: expected 8-bit colour frames from the decoder", path_, index_));
    PendingFrame p;
    p.index = index_;
    p.name = fmt::format("{} frame {}", path_, index_);
    // The container's presentation time, unless --fps says otherwise: variable frame rate videos
    // keep their real spacing.
    const double t_video_s = options_.fps > 0.0 ? static_cast<double>(index_) / options_.fps : capture_.get(cv::CAP_PROP_POS_MSEC) * 1e-3;
    p.t_s = t_video_s / options_.slowmotion_factor;
    if (index_ > 0 && !(p.t_s > last_t_s_))
      throw InputError(
          fmt::format("{}: frame {} at {} s is not after the previous frame's {} s (the container's times are unusable: pass --fps)", path_,
                      index_, p.t_s, last_t_s_));
    last_t_s_ = p.t_s;
    ++index_;
    p.decode = [frame, name = p.name, o = options_, table = table_] {
      return decodeBgr8(frame->data, frame->cols, frame->rows, frame->step, *table, o, name);
    };
    return p;
  }
  std::size_t expectedFrames() const override { return expected_; }
  std::string description() const override {
    return options_.fps > 0.0 ? fmt::format("{} frames of {} at {} frames/s (--fps)", index_, path_, options_.fps)
                              : fmt::format("{} frames of {} ({} frames/s in the container)", index_, path_, container_fps_);
  }

 private:
  std::string path_;
  FrameSourceOptions options_;
  std::shared_ptr<const std::vector<float>> table_;  // shared with pending frames, which may outlive the source
  cv::VideoCapture capture_;
  double container_fps_ = 0.0, last_t_s_ = 0.0;
  std::size_t expected_ = 0, index_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> openVideoSource(const std::filesystem::path& path, const FrameSourceOptions& o) {
  return std::make_unique<VideoSource>(path, o);
}

}  // namespace leo::eventcam
