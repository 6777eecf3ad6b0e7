#include "leo/sim/io/png_file.h"

#include <opencv2/imgcodecs.hpp>

#include <stdexcept>
#include <string_view>
#include <vector>

#include "leo/core/atomic_file.h"

namespace leo::sim {

void writePngAtomically(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) throw std::runtime_error("PNG encoding failed for " + path.string());
  writeFileAtomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace leo::sim
