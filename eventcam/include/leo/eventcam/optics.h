#pragma once
// Scene luminance → sensor-plane illuminance through the lens: E = π L T / (4 N²) · cos⁴ θ
// (the camera equation for an object far beyond the focal length; θ the off-axis angle).
#include <vector>

namespace leo::eventcam {

struct OpticsOptions {
  double f_number = 1.4;
  double transmission = 0.9;  // lens transmission T
  bool cos4_falloff = true;
  void check() const;

  // The f-number is the camera's, not a key of its own.
  template <class Archive>
  void visit(Archive& a) {
    a("transmission", transmission, "lens transmission T");
    a("cos4_falloff", cos4_falloff, "natural vignetting, cos⁴ of the chief ray's angle");
  }
};

double sensorIlluminanceLux(double luminance_cd_m2, double f_number, double transmission, double cos_theta);

// Per-pixel cos θ of the chief ray, for a pinhole with focal length f_px and principal point (cx, cy).
std::vector<float> chiefRayCosines(int width, int height, double f_px, double cx, double cy);

// Converts an image of `channels` interleaved values per pixel (luminance, or photometric RGB, in
// cd/m²) into sensor illuminance (lux) in place; cos_theta has one value per pixel.
void applyOptics(std::vector<float>& luminance_to_lux, const std::vector<float>& cos_theta, const OpticsOptions& o, int channels = 1);

}  // namespace leo::eventcam
