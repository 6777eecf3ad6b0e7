#include "leo/detect/skeleton.h"

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/ximgproc.hpp>

#include "leo/core/error.h"

namespace leo::detect {

std::vector<Eigen::Vector2d> skeletonPoints(const std::vector<float>& probability, int width, int height, const SkeletonOptions& o) {
  o.check();
  cv::Mat binary(height, width, CV_8U);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      binary.at<uchar>(y, x) =
          probability[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] >= o.binarise_threshold
              ? 255
              : 0;
  cv::Mat thin;
  cv::ximgproc::thinning(binary, thin, cv::ximgproc::THINNING_ZHANGSUEN);
  std::vector<Eigen::Vector2d> points;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (thin.at<uchar>(y, x)) points.emplace_back(x, y);
  if (static_cast<int>(points.size()) < o.min_skeleton_px) points.clear();
  return points;
}

}  // namespace leo::detect
