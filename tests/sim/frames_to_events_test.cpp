#include "leo/sim/run/frames_to_events.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "leo/core/error.h"
#include "leo/render/camera_model.h"

namespace leo::sim {
namespace {
namespace fs = std::filesystem;

// Frames from `first_bad` on fail to decode, the first of them slowly: with several decoding
// threads a later frame's error is raised first.
class FailingFrames : public eventcam::FrameSource {
 public:
  FailingFrames(int width, int height, std::size_t frames, std::size_t first_bad)
      : width_(width), height_(height), frames_(frames), first_bad_(first_bad) {}
  std::optional<eventcam::PendingFrame> next() override {
    if (next_ >= frames_) return std::nullopt;
    eventcam::PendingFrame p;
    p.index = next_;
    p.t_s = 0.01 * static_cast<double>(next_);
    p.name = "frame " + std::to_string(next_);
    p.decode = [k = next_, w = width_, h = height_, bad = first_bad_] {
      if (k >= bad) {
        if (k == bad) std::this_thread::sleep_for(std::chrono::milliseconds(100));
        throw InputError("frame " + std::to_string(k) + ": unreadable");
      }
      return eventcam::DecodedFrame{std::vector<float>(static_cast<std::size_t>(w) * h, 1.0f + 0.1f * static_cast<float>(k)), {}};
    };
    ++next_;
    return p;
  }
  std::size_t expectedFrames() const override { return frames_; }
  std::string description() const override { return "failing frames"; }

 private:
  int width_, height_;
  std::size_t frames_, first_bad_, next_ = 0;
};

TEST(FramesToEvents, ABadFrameDecodedInParallelIsReportedInFrameOrder) {
  const Scenario s = loadScenario(fs::path(LEOSIM_SOURCE_DIR) / "configs/scenarios/default.yaml");
  for (int attempt = 0; attempt < 3; ++attempt) {
    const render::CameraModel camera(s.bench.camera);
    FailingFrames source(camera.width(), camera.height(), 12, 3);
    FramesToEventsOptions o;
    o.threads = 4;
    try {
      framesToEvents(source, s, s.dvs, o);
      FAIL() << "a bad frame went through";
    } catch (const InputError& e) {
      EXPECT_STREQ(e.what(), "frame 3: unreadable");
    }
  }
}

}  // namespace
}  // namespace leo::sim
