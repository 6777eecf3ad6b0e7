#include "leo/eventcam/io/frame_source.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include "leo/core/error.h"
#include "leo/eventcam/io/frame_sequence.h"
#include "frame_exr_file.h"
#include "leo/eventcam/io/media_codecs.h"

namespace leo::eventcam {
namespace fs = std::filesystem;

void FrameSourceOptions::check() const {
  if (width <= 0 || height <= 0) throw OptionError("width", "a sensor size > 0", fmt::format("{} x {}", width, height));
  if (!(cd_m2_per_count > 0.0) || !std::isfinite(cd_m2_per_count))
    throw OptionError("cd_m2_per_count", "a number > 0", fmt::format("{}", cd_m2_per_count));
  if (!(fps >= 0.0) || !std::isfinite(fps)) throw OptionError("fps", "a number >= 0 (0: the source's own times)", fmt::format("{}", fps));
  if (!(slowmotion_factor > 0.0) || !std::isfinite(slowmotion_factor))
    throw OptionError("slowmotion_factor", "a number > 0", fmt::format("{}", slowmotion_factor));
}

const MediaCodecs& mediaCodecs() {
  static MediaCodecs table;
  return table;
}

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

const std::set<std::string>& imageExtensions() {
  static const std::set<std::string> kImages{".exr", ".png", ".tif", ".tiff", ".jpg", ".jpeg", ".bmp", ".pgm", ".ppm"};
  return kImages;
}

const std::set<std::string>& videoExtensions() {
  static const std::set<std::string> kVideos{".mp4", ".avi", ".mov", ".mkv", ".webm", ".m4v", ".mpg", ".mpeg"};
  return kVideos;
}

// Image files listed with their times, decoded on whichever thread asks.
class ImageListSource : public FrameSource {
 public:
  ImageListSource(std::vector<FrameEntry> frames, std::string description, const FrameSourceOptions& o)
      : frames_(std::move(frames)), description_(std::move(description)), options_(o) {}
  std::optional<PendingFrame> next() override {
    if (next_ >= frames_.size()) return std::nullopt;
    const FrameEntry& f = frames_[next_];
    PendingFrame p;
    p.index = next_++;
    p.t_s = f.t_s;
    p.name = f.file.string();
    p.decode = [file = f.file, o = options_] { return decodeImageFile(file, o); };
    return p;
  }
  std::size_t expectedFrames() const override { return frames_.size(); }
  std::string description() const override { return description_; }

 private:
  std::vector<FrameEntry> frames_;
  std::string description_;
  FrameSourceOptions options_;
  std::size_t next_ = 0;
};

// Without timestamps.csv: every image in the folder, in name order, 1 / fps apart (v2e's
// --input_frame_rate for a folder).
std::vector<FrameEntry> evenlySpacedImages(const fs::path& dir, double fps) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && imageExtensions().count(lower(entry.path().extension().string()))) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.size() < 2)
    throw InputError(fmt::format("{}: expected at least 2 image files ({}), found {}", dir.string(), ".exr .png .tif .jpg", files.size()));
  std::vector<FrameEntry> frames;
  for (size_t k = 0; k < files.size(); ++k) frames.push_back({files[k], static_cast<double>(k) / fps});
  return frames;
}

}  // namespace

std::unique_ptr<FrameSource> openFrameSource(const fs::path& path, const FrameSourceOptions& o) {
  o.check();
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    const bool indexed = fs::exists(path / "timestamps.csv");
    if (!indexed && o.fps <= 0.0)
      throw InputError(path.string() + ": no timestamps.csv ('file,t_s' rows) in this folder; pass --fps to space its images evenly");
    std::vector<FrameEntry> frames = indexed ? readFrameIndex(path) : evenlySpacedImages(path, o.fps);
    for (auto& f : frames) f.t_s /= o.slowmotion_factor;
    const std::string description = indexed ? fmt::format("{} frames from {}", frames.size(), (path / "timestamps.csv").string())
                                            : fmt::format("{} images in {} at {} frames/s", frames.size(), path.string(), o.fps);
    return std::make_unique<ImageListSource>(std::move(frames), description, o);
  }
  if (!fs::exists(path, ec)) throw InputError(path.string() + ": no such folder or video file");
  const std::string ext = lower(path.extension().string());
  if (ext == ".bag") return openBagFrameSource(path, "/dvs/image_raw", o);
  if (videoExtensions().count(ext)) {
    if (!mediaCodecs().open_video) throw MediaCodecsMissing(path.string());
    return mediaCodecs().open_video(path, o);
  }
  throw InputError(path.string() +
                   ": expected a folder of frames, a video (.mp4 .avi .mov .mkv .webm .m4v .mpg) or a ROS bag (.bag), got a '" + ext +
                   "' file");
}

DecodedFrame decodeImageFile(const fs::path& file, const FrameSourceOptions& o) {
  if (lower(file.extension().string()) == ".exr") return decodeExrFile(file, o);
  if (!mediaCodecs().decode_image) throw MediaCodecsMissing(file.string());
  return mediaCodecs().decode_image(file, o);
}

}  // namespace leo::eventcam
