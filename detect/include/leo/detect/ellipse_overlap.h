#pragma once
// How much two image ellipses overlap: the score that decides whether a detection is the ring.
#include "leo/detect/conic.h"

namespace leo::detect {

// Intersection over union of the two filled ellipses, in [0, 1]. Each is taken as its inscribed
// 256-gon (area within 0.01 % of the ellipse's), so the intersection is that of two convex polygons;
// 0 when either ellipse has no area.
double ellipseIoU(const Ellipse& a, const Ellipse& b);

}  // namespace leo::detect
