#pragma once
// Incoherent rays traced through Embree's packet kernels, in consecutive groups of the widest
// packet the CPU runs natively. A path batch's rays come out in pixel order, so neighbours leave
// nearby points (and shadow rays grouped by light head the same way): with 16-wide packets the
// bench frame's bounce and shadow rays took 72 ms against 99 ms through rtcIntersect1M /
// rtcOccluded1M's incoherent streams (bounce 47.6 -> 43.8, shadow 51.6 -> 28.5).
#include <embree3/rtcore.h>

#include <cstddef>

namespace leo::render {

// 16, 8 or 4: the widest packet `device` supports natively; 1 where it has none.
int nativePacketWidth(RTCDevice device);

// Each ray's result is what Embree gives it in its packet: equal to the ray traced alone but for
// Embree's own rounding in about one ray per million (measured on the bench frame), so a batch must
// be made of the same rays in the same order for its results to repeat.
void intersectInPackets(RTCScene scene, RTCIntersectContext* context, int width, RTCRayHit* rays, std::size_t n);
void occludedInPackets(RTCScene scene, RTCIntersectContext* context, int width, RTCRay* rays, std::size_t n);

}  // namespace leo::render
