#pragma once
// The sRGB transfer function (IEC 61966-2-1), on values in [0, 1]: 8-bit textures and previews
// (render), 8-bit frames and videos fed to the sensor (eventcam).

namespace leo {

double srgbToLinear(double encoded);
double linearToSrgb(double linear);

}  // namespace leo
