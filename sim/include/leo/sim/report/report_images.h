#pragma once
// Images as data URIs for a self-contained page: PNG-encoded by OpenCV, then base64.
#include <opencv2/core.hpp>
#include <string>

namespace leo::sim {

std::string base64Encoded(const std::string& bytes);
std::string pngDataUri(const cv::Mat& image);  // 8-bit grey or BGR

}  // namespace leo::sim
