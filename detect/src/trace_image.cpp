#include "leo/detect/trace_image.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "leo/core/atomic_file.h"
#include "leo/core/error.h"
#include "leo/core/angle.h"

namespace leo::detect {
namespace {

constexpr int kScale = 2;  // the sensor's 346 × 260 is small on a screen

cv::Mat greyPanel(const std::vector<float>& values, int width, int height, bool log_scale) {
  float peak = 0.0f;
  for (float v : values) peak = std::max(peak, v);
  cv::Mat m(height, width, CV_8UC3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float v = values[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
      const double s = peak <= 0.0f ? 0.0
                       : log_scale  ? std::log1p(static_cast<double>(v)) / std::log1p(static_cast<double>(peak))
                                    : static_cast<double>(v / peak);
      const auto g = static_cast<unsigned char>(std::lround(255.0 * std::clamp(s, 0.0, 1.0)));
      m.at<cv::Vec3b>(y, x) = {g, g, g};
    }
  cv::Mat big;
  cv::resize(m, big, {}, kScale, kScale, cv::INTER_NEAREST);
  return big;
}

void drawEllipse(cv::Mat& m, const Ellipse& e, const cv::Scalar& bgr) {
  const cv::Point2d c(e.centre_px.x() * kScale + 0.5 * (kScale - 1), e.centre_px.y() * kScale + 0.5 * (kScale - 1));
  cv::ellipse(
      m,
      cv::RotatedRect(c, cv::Size2f(static_cast<float>(2 * e.semi_major_px * kScale), static_cast<float>(2 * e.semi_minor_px * kScale)),
                      static_cast<float>(degreesFromRadians(e.angle_rad))),
      bgr, 1, cv::LINE_AA);
}

}  // namespace

void writeTraceImage(const std::filesystem::path& png, const DetectionTrace& trace, const WindowDetection& detection,
                     const std::optional<Ellipse>& truth) {
  const int w = trace.width, h = trace.height;
  cv::Mat hist = greyPanel(trace.histogram, w, h, true);
  cv::Mat prob = greyPanel(trace.probability, w, h, false);
  cv::Mat fit(h * kScale, w * kScale, CV_8UC3, cv::Scalar(0, 0, 0));
  auto dot = [&](const Eigen::Vector2d& p, const cv::Vec3b& colour) {
    const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    for (int dy = 0; dy < kScale; ++dy)
      for (int dx = 0; dx < kScale; ++dx) fit.at<cv::Vec3b>(y * kScale + dy, x * kScale + dx) = colour;
  };
  for (const auto& p : trace.skeleton) dot(p, {128, 128, 128});
  for (const auto& p : trace.inliers) dot(p, {0, 220, 0});
  if (truth) drawEllipse(fit, *truth, {255, 120, 0});
  if (detection.found) drawEllipse(fit, detection.ellipse, {0, 0, 255});
  std::vector<cv::Mat> panels{hist, prob, fit};
  if (!trace.markers.empty()) {
    // The marker head's map, with the found ellipse for reference.
    cv::Mat markers = greyPanel(trace.markers, w, h, false);
    if (detection.found) drawEllipse(markers, detection.ellipse, {0, 0, 255});
    panels.push_back(markers);
  }
  cv::Mat row;
  cv::hconcat(panels, row);
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", row, bytes)) throw std::runtime_error("cannot encode " + png.string());
  writeFileAtomically(png, std::string(bytes.begin(), bytes.end()));
}

}  // namespace leo::detect
