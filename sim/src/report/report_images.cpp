#include "leo/sim/report/report_images.h"

#include <opencv2/imgcodecs.hpp>
#include <vector>

#include <stdexcept>

namespace leo::sim {

// Base64 is a dozen lines and none of the stack's libraries exposes an encoder as API (OpenCV's
// is internal), so it is written here rather than pulled in as another dependency.
std::string base64Encoded(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const auto b = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                   static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(b >> 18) & 63], out += kAlphabet[(b >> 12) & 63], out += kAlphabet[(b >> 6) & 63], out += kAlphabet[b & 63];
  }
  if (i + 1 == bytes.size()) {
    const auto b = static_cast<unsigned char>(bytes[i]) << 16;
    out += kAlphabet[(b >> 18) & 63], out += kAlphabet[(b >> 12) & 63], out += "==";
  } else if (i + 2 == bytes.size()) {
    const auto b = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += kAlphabet[(b >> 18) & 63], out += kAlphabet[(b >> 12) & 63], out += kAlphabet[(b >> 6) & 63], out += '=';
  }
  return out;
}

std::string pngDataUri(const cv::Mat& image) {
  std::vector<unsigned char> png;
  // Level 9 makes no difference to what is shown and keeps the reports' event frames small.
  if (!cv::imencode(".png", image, png, {cv::IMWRITE_PNG_COMPRESSION, 9}))
    throw std::runtime_error("cannot PNG-encode an image for the report");
  return "data:image/png;base64," + base64Encoded(std::string(png.begin(), png.end()));
}

}  // namespace leo::sim
