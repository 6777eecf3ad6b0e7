#pragma once
// Linear Rec.709 RGB carried in photometric units: Y = 0.2126 R + 0.7152 G + 0.0722 B is the
// luminance (cd/m²) of a radiance, the illuminance (lux) of an irradiance.
#include <Eigen/Core>

#include "leo/core/srgb.h"

namespace leo::render {

using Rgb = Eigen::Array3d;

inline double luminance(const Rgb& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

// A tint scaled to unit luminance, so a light keeps its stated lux or cd/m² whatever its colour.
Rgb unitLuminanceTint(const Rgb& tint);
// The linear Rec.709 colour of a blackbody at `kelvin`, at unit luminance (Planck's law against the
// CIE 1931 observer, in the multi-lobe Gaussian fit of Wyman, Sloan & Shirley 2013).
Rgb blackbodyTint(double kelvin);

using leo::linearToSrgb;  // the sRGB transfer function lives in core, shared with eventcam
using leo::srgbToLinear;

}  // namespace leo::render
