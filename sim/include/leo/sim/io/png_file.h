#pragma once
// PNG output for labels and plots: encoded in memory, then written atomically, so a killed run
// never leaves half an image behind.
#include <filesystem>
#include <opencv2/core.hpp>

namespace leo::sim {

void writePngAtomically(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace leo::sim
