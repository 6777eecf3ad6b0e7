#include "leo/eventcam/optics.h"

#include <fmt/format.h>

#include <cmath>

#include "leo/core/error.h"

namespace leo::eventcam {

void OpticsOptions::check() const {
  if (!(f_number >= 0.5 && f_number <= 64.0)) throw OptionError("f_number", "a number in [0.5, 64]", fmt::format("{}", f_number));
  if (!(transmission > 0.0 && transmission <= 1.0))
    throw OptionError("transmission", "a number in (0, 1]", fmt::format("{}", transmission));
}

double sensorIlluminanceLux(double luminance_cd_m2, double f_number, double transmission, double cos_theta) {
  const double c2 = cos_theta * cos_theta;
  return M_PI * luminance_cd_m2 * transmission / (4.0 * f_number * f_number) * c2 * c2;
}

std::vector<float> chiefRayCosines(int width, int height, double f_px, double cx, double cy) {
  std::vector<float> c(static_cast<size_t>(width) * static_cast<size_t>(height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double dx = x - cx, dy = y - cy;
      c[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)] =
          static_cast<float>(f_px / std::sqrt(f_px * f_px + dx * dx + dy * dy));
    }
  return c;
}

void applyOptics(std::vector<float>& image, const std::vector<float>& cos_theta, const OpticsOptions& o, int channels) {
  o.check();
  const auto c = static_cast<size_t>(channels);
  for (size_t i = 0; i < image.size(); ++i)
    image[i] = static_cast<float>(
        sensorIlluminanceLux(image[i], o.f_number, o.transmission, o.cos4_falloff ? static_cast<double>(cos_theta[i / c]) : 1.0));
}

}  // namespace leo::eventcam
