#include "leo/detect/pipeline.h"

#include <fmt/format.h>

#include <chrono>
#include <optional>

#include "leo/core/error.h"

namespace leo::detect {
namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }
}  // namespace

void DetectionOptions::check() const {
  window.check();
  skeleton.check();
  ransac.check();
  if (!(ring_radius_m > 0.0)) throw OptionError("ring_radius_m", "a number > 0", fmt::format("{}", ring_radius_m));
}

DetectionPipeline::DetectionPipeline(const RingFilter& filter, const render::CameraModel& camera, const DetectionOptions& options)
    : filter_(filter), camera_(camera), options_(options) {
  options_.check();
}

WindowDetection DetectionPipeline::detect(const eventcam::EventStream& events, const EventWindow& window, const Eigen::Vector3d* previous_normal) const {
  WindowDetection d;
  d.window = window;
  const auto t0 = Clock::now();
  const int w = camera_.width(), h = camera_.height();
  const std::vector<float> histogram = eventHistogram(events, window, w, h, filter_.options().input_channels);
  d.timing.histogram_ms = msSince(t0);
  auto t = Clock::now();
  const std::vector<float> probability = filter_.apply(histogram, w, h);
  d.timing.filter_ms = msSince(t);
  t = Clock::now();
  std::vector<Eigen::Vector2d> points = skeletonPoints(probability, w, h, options_.skeleton);
  d.skeleton_pixels = static_cast<int>(points.size());
  // RANSAC works on the pinhole image, where a circle's image is exactly a conic.
  if (camera_.hasDistortion())
    for (auto& p : points) p = camera_.undistortPixel(p);
  d.timing.skeleton_ms = msSince(t);
  if (!points.empty()) {
    t = Clock::now();
    const auto e = ransacEllipse(points, options_.ransac);
    d.timing.ransac_ms = msSince(t);
    if (e) {
      t = Clock::now();
      try {
        auto poses = circlePosesFromConic(e->conic, camera_.K(), options_.ring_radius_m);
        // Two circle sections fit the cone: keep the one that continues the previous normal, or
        // the more frontal one on the first window.
        auto score = [&](const CirclePose& p) { return previous_normal ? p.normal_cam.dot(*previous_normal) : -p.normal_cam.z(); };
        if (score(poses[1]) > score(poses[0])) std::swap(poses[0], poses[1]);
        d.pose = poses[0];
        d.alternative = poses[1];
        d.found = true;
        d.ellipse = e->ellipse;
        d.inliers = e->inliers;
      } catch (const std::invalid_argument&) {
        d.found = false;
      }
      d.timing.pose_ms = msSince(t);
    }
  }
  d.timing.total_ms = msSince(t0);
  return d;
}

std::vector<WindowDetection> DetectionPipeline::run(const eventcam::EventStream& events) const {
  std::vector<WindowDetection> out;
  std::optional<Eigen::Vector3d> last_normal;
  for (const auto& w : splitIntoWindows(events, options_.window)) {
    out.push_back(detect(events, w, last_normal ? &*last_normal : nullptr));
    if (out.back().found) last_normal = out.back().pose.normal_cam;
  }
  return out;
}

}  // namespace leo::detect
