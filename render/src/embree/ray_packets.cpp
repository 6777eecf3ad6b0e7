#include "embree/ray_packets.h"

#include <algorithm>

namespace leo::render {
namespace {

void tracePacket(const int* valid, RTCScene s, RTCIntersectContext* c, RTCRayHit4* p) { rtcIntersect4(valid, s, c, p); }
void tracePacket(const int* valid, RTCScene s, RTCIntersectContext* c, RTCRayHit8* p) { rtcIntersect8(valid, s, c, p); }
void tracePacket(const int* valid, RTCScene s, RTCIntersectContext* c, RTCRayHit16* p) { rtcIntersect16(valid, s, c, p); }
void tracePacket(const int* valid, RTCScene s, RTCIntersectContext* c, RTCRay4* p) { rtcOccluded4(valid, s, c, p); }
void tracePacket(const int* valid, RTCScene s, RTCIntersectContext* c, RTCRay8* p) { rtcOccluded8(valid, s, c, p); }
void tracePacket(const int* valid, RTCScene s, RTCIntersectContext* c, RTCRay16* p) { rtcOccluded16(valid, s, c, p); }

template <class PacketRay>
void loadRay(PacketRay& p, int k, const RTCRay& r) {
  p.org_x[k] = r.org_x, p.org_y[k] = r.org_y, p.org_z[k] = r.org_z, p.tnear[k] = r.tnear;
  p.dir_x[k] = r.dir_x, p.dir_y[k] = r.dir_y, p.dir_z[k] = r.dir_z, p.time[k] = r.time;
  p.tfar[k] = r.tfar, p.mask[k] = r.mask, p.id[k] = r.id, p.flags[k] = r.flags;
}

// Consecutive groups of K rays through one packet each: `load` fills lane k from a ray, `store`
// copies lane k's result back. Idle lanes of the last packet hold a copy of its first ray (finite,
// never traced).
template <class Packet, int K, class Ray, class Load, class Store>
void traceAll(RTCScene scene, RTCIntersectContext* context, Ray* rays, std::size_t n, Load load, Store store) {
  alignas(64) Packet p;
  alignas(64) int valid[K];
  for (std::size_t i = 0; i < n; i += K) {
    const int m = static_cast<int>(std::min<std::size_t>(K, n - i));
    Ray* in = rays + i;
    for (int k = 0; k < K; ++k) {
      valid[k] = k < m ? -1 : 0;
      load(p, k, in[k < m ? k : 0]);
    }
    tracePacket(valid, scene, context, &p);
    for (int k = 0; k < m; ++k) store(p, k, in[k]);
  }
}

template <class Packet, int K>
void intersectAll(RTCScene scene, RTCIntersectContext* context, RTCRayHit* rays, std::size_t n) {
  traceAll<Packet, K>(
      scene, context, rays, n,
      [](Packet& p, int k, const RTCRayHit& r) {
        loadRay(p.ray, k, r.ray);
        p.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        p.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
      },
      [](const Packet& p, int k, RTCRayHit& r) {
        r.ray.tfar = p.ray.tfar[k];
        r.hit.Ng_x = p.hit.Ng_x[k], r.hit.Ng_y = p.hit.Ng_y[k], r.hit.Ng_z = p.hit.Ng_z[k];
        r.hit.u = p.hit.u[k], r.hit.v = p.hit.v[k];
        r.hit.primID = p.hit.primID[k], r.hit.geomID = p.hit.geomID[k], r.hit.instID[0] = p.hit.instID[0][k];
      });
}

template <class Packet, int K>
void occludedAll(RTCScene scene, RTCIntersectContext* context, RTCRay* rays, std::size_t n) {
  traceAll<Packet, K>(
      scene, context, rays, n, [](Packet& p, int k, const RTCRay& r) { loadRay(p, k, r); },
      [](const Packet& p, int k, RTCRay& r) { r.tfar = p.tfar[k]; });
}

}  // namespace

int nativePacketWidth(RTCDevice device) {
  if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)) return 16;
  if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED)) return 8;
  if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED)) return 4;
  return 1;
}

void intersectInPackets(RTCScene scene, RTCIntersectContext* context, int width, RTCRayHit* rays, std::size_t n) {
  switch (width) {
    case 16: return intersectAll<RTCRayHit16, 16>(scene, context, rays, n);
    case 8: return intersectAll<RTCRayHit8, 8>(scene, context, rays, n);
    case 4: return intersectAll<RTCRayHit4, 4>(scene, context, rays, n);
    default: rtcIntersect1M(scene, context, rays, static_cast<unsigned>(n), sizeof(RTCRayHit));
  }
}

void occludedInPackets(RTCScene scene, RTCIntersectContext* context, int width, RTCRay* rays, std::size_t n) {
  switch (width) {
    case 16: return occludedAll<RTCRay16, 16>(scene, context, rays, n);
    case 8: return occludedAll<RTCRay8, 8>(scene, context, rays, n);
    case 4: return occludedAll<RTCRay4, 4>(scene, context, rays, n);
    default: rtcOccluded1M(scene, context, rays, static_cast<unsigned>(n), sizeof(RTCRay));
  }
}

}  // namespace leo::render
