#pragma once
// The diffuse filter: the light that reaches a diffuse surface by way of other surfaces, and the
// light of the wide lamps, averaged over neighbouring pixels on the same flat piece of it.
//
// On the bench the camera sees black walls (83 % of the image) lit, besides the lamps, by what the
// moving foil reflects onto them: the panels' and the sun's images, spread by the foil's roughness
// over tens of centimetres of wall, tens of pixels. A path finds that light only by bouncing off the
// wall into the foil and on to a lamp, so a few paths a pixel leave it noisy, and as the foil moves
// the noise flickers and becomes events. The irradiance itself is smooth at the scale of a pixel
// (irradiance caching rests on the same fact; Ward, Rubinstein and Clear 1988): averaging each
// pixel's indirect estimate (path_estimate.h) with its neighbours' on the same surface gives it the
// samples of hundreds of pixels. So is the panels' direct light: a 30 cm diffuser a metre from the
// mock-up casts a penumbra tens of centimetres wide on the wall behind, which four shadow rays a
// pixel turn into steps of a quarter as the mock-up moves through them (each step an event). The
// sun's and the small lamp's light, which carry the sharp shadows, stays per pixel. Box, separable,
// radius r: a pixel averages the (2r + 1)² pixels around it that lie on its surface and are reached
// through a pixel of it in its own column.
#include <cstdint>
#include <vector>

#include "leo/render/color.h"

namespace leo::render {

// Pixels on one flat piece of one shape share a key: the shape, and its geometric normal rounded
// (so a box's faces, or a curved shape's facets, are apart). -1: not filtered.
std::int64_t diffuseSurfaceKey(int shape, const Eigen::Vector3d& geometric_normal);

// Per pixel, row-major: the sum of the split samples' incident radiance and their number, and the
// surface key. Returns each pixel's mean incident radiance over its neighbourhood (zero where no
// split sample fell).
std::vector<Rgb> filterIncidentRadiance(int width, int height, const std::vector<Rgb>& incident_sum, const std::vector<float>& split_count,
                                        const std::vector<std::int64_t>& surface_key, int radius_px);

}  // namespace leo::render
