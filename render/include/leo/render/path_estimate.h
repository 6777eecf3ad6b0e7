#pragma once
// One path's radiance, split where the diffuse filter (diffuse_filter.h) needs it.
//
// Where the camera ray lands on a diffuse surface, the light that reached that point by way of
// another surface (a bounce off the foil, the port, another wall) and the light the wide lamps give
// it directly (Light::wide: the Earthshine panels, whose shadows are soft) are kept apart as the
// radiance arriving there, divided by the vertex's weight f cos θ / pdf (its albedo), so that
// neighbouring pixels on the same surface can average it before it is weighted back. Emission seen
// directly and the sharp lamps' light (the sun's disc, the small light by the camera) stay in
// `direct`: they carry the shadows' sharp edges.
#include <cstdint>

#include "leo/render/color.h"

namespace leo::render {

struct PathEstimate {
  Rgb direct = Rgb::Zero();
  Rgb incident = Rgb::Zero();       // split only: the filtered light reaching the first vertex / throughput
  Rgb throughput = Rgb::Zero();     // split only: the first vertex's f cos θ / pdf
  std::int64_t first_surface = -1;  // split only: diffuseSurfaceKey of where the camera ray landed
  bool split = false;
  Rgb total() const { return split ? Rgb(direct + throughput * incident) : direct; }
};

}  // namespace leo::render
