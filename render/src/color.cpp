#include "leo/render/color.h"

#include <cmath>

#include "leo/core/error.h"

namespace leo::render {
namespace {

double lobe(double x, double mu, double s1, double s2) {
  const double t = (x - mu) / (x < mu ? s1 : s2);
  return std::exp(-0.5 * t * t);
}

// CIE 1931 2° colour-matching functions, Wyman–Sloan–Shirley piecewise-Gaussian fit (λ in nm).
Eigen::Vector3d cmf(double nm) {
  return {1.056 * lobe(nm, 599.8, 37.9, 31.0) + 0.362 * lobe(nm, 442.0, 16.0, 26.7) - 0.065 * lobe(nm, 501.1, 20.4, 26.2),
          0.821 * lobe(nm, 568.8, 46.9, 40.5) + 0.286 * lobe(nm, 530.9, 16.3, 31.1),
          1.217 * lobe(nm, 437.0, 11.8, 36.0) + 0.681 * lobe(nm, 459.0, 26.0, 13.8)};
}

double planck(double nm, double kelvin) {
  constexpr double h = 6.62607015e-34, c = 2.99792458e8, k = 1.380649e-23, metres_per_nm = 1e-9;
  const double l = nm * metres_per_nm;
  return 2.0 * h * c * c / (std::pow(l, 5) * (std::exp(h * c / (l * k * kelvin)) - 1.0));
}

}  // namespace

Rgb unitLuminanceTint(const Rgb& tint) {
  const double y = luminance(tint);
  if (!(y > 0.0) || (tint < 0.0).any())
    throw OptionError("tint_rgb", "non-negative values with a positive luminance", "a zero or negative colour");
  return tint / y;
}

Rgb blackbodyTint(double kelvin) {
  if (!(kelvin >= 1000.0 && kelvin <= 40000.0))
    throw OptionError("cct_k", "a colour temperature in [1000, 40000] K", std::to_string(kelvin));
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  for (double nm = 380.0; nm <= 780.0; nm += 1.0) xyz += planck(nm, kelvin) * cmf(nm);
  Eigen::Matrix3d xyz_to_rgb;  // XYZ → linear Rec.709 (D65)
  xyz_to_rgb << 3.2404542, -1.5371385, -0.4985314, -0.9692660, 1.8760108, 0.0415560, 0.0556434, -0.2040259, 1.0572252;
  Eigen::Vector3d rgb = xyz_to_rgb * xyz;
  rgb = rgb.cwiseMax(0.0);  // very warm blackbodies fall just outside Rec.709
  return unitLuminanceTint(rgb.array());
}

}  // namespace leo::render
