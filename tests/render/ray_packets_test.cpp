// Rays traced in Embree packets give what rtcIntersect1 / rtcOccluded1 give them one by one, at
// every packet width the CPU runs, for counts that leave idle lanes, and touch no ray past the count.
#include "embree/ray_packets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "leo/core/rng.h"
#include "leo/render/scene.h"

namespace leo::render {
namespace {

// 300 random triangles in the unit cube, as one committed scene.
struct TriangleSoup {
  RTCDevice device = rtcNewDevice(nullptr);
  RTCScene scene = rtcNewScene(device);
  TriangleSoup() {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    constexpr unsigned kTriangles = 300;
    auto* v =
        static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * kTriangles));
    auto* t =
        static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), kTriangles));
    RandomSequence rng(3, RngStream::kTest);
    for (unsigned i = 0; i < kTriangles; ++i) {
      const Eigen::Vector3d c(rng.uniform(), rng.uniform(), rng.uniform());
      for (unsigned k = 0; k < 3; ++k) {
        for (int a = 0; a < 3; ++a) v[9 * i + 3 * k + static_cast<unsigned>(a)] = static_cast<float>(c[a] + rng.uniform(-0.08, 0.08));
        t[3 * i + k] = 3 * i + k;
      }
    }
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene);
  }
  ~TriangleSoup() {
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
  }
};

// Rays from around the cube into it, half of them stopping short (so some shadow rays are clear).
std::vector<RTCRayHit> randomRays(std::size_t n) {
  RandomSequence rng(11, RngStream::kTest);
  std::vector<RTCRayHit> rays;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d o(rng.uniform(-0.5, 1.5), rng.uniform(-0.5, 1.5), rng.uniform(-0.5, 1.5));
    const Eigen::Vector3d to(rng.uniform(), rng.uniform(), rng.uniform());
    const double far = i % 2 ? std::numeric_limits<double>::infinity() : rng.uniform(0.1, 1.0);
    rays.push_back(embreeRay(o, (to - o).normalized(), far, 0.0));
  }
  return rays;
}

// check(width, n) at every packet width the CPU runs natively (and 1: Embree's own streams), for
// counts that leave idle lanes.
template <class Check>
void forEveryWidthAndCount(RTCDevice device, Check check) {
  for (int width : {1, 4, 8, 16})
    if (width <= std::max(1, nativePacketWidth(device)))
      for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{17}, std::size_t{999}}) check(width, n);
}

TEST(RayPackets, HitsAreTheOneByOneHitsAtEveryWidthAndCount) {
  TriangleSoup soup;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  const std::vector<RTCRayHit> rays = randomRays(1000);
  std::vector<RTCRayHit> single = rays;
  int hits = 0;
  for (RTCRayHit& r : single) {
    rtcIntersect1(soup.scene, &ctx, &r);
    hits += r.hit.geomID != RTC_INVALID_GEOMETRY_ID;
  }
  ASSERT_GT(hits, 200);
  ASSERT_LT(hits, 1000);
  forEveryWidthAndCount(soup.device, [&](int width, std::size_t n) {
    std::vector<RTCRayHit> packed = rays;
    intersectInPackets(soup.scene, &ctx, width, packed.data(), n);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const RTCRayHit& want = i < n ? single[i] : rays[i];  // past the count: untouched
      const RTCRayHit& got = packed[i];
      ASSERT_EQ(got.hit.geomID, want.hit.geomID) << "width " << width << " n " << n << " ray " << i;
      if (want.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
      EXPECT_EQ(got.hit.primID, want.hit.primID) << "width " << width << " ray " << i;
      EXPECT_EQ(got.hit.instID[0], want.hit.instID[0]);
      EXPECT_NEAR(got.ray.tfar, want.ray.tfar, 1e-6f * want.ray.tfar) << "width " << width << " ray " << i;
      EXPECT_NEAR(got.hit.u, want.hit.u, 1e-5f);
      EXPECT_NEAR(got.hit.v, want.hit.v, 1e-5f);
      const Eigen::Vector3f ng_got(got.hit.Ng_x, got.hit.Ng_y, got.hit.Ng_z), ng_want(want.hit.Ng_x, want.hit.Ng_y, want.hit.Ng_z);
      EXPECT_GT(ng_got.normalized().dot(ng_want.normalized()), 1.0f - 1e-6f);
    }
  });
}

TEST(RayPackets, OcclusionIsTheOneByOneOcclusionAtEveryWidthAndCount) {
  TriangleSoup soup;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  std::vector<RTCRay> rays;
  for (const RTCRayHit& r : randomRays(1000)) rays.push_back(r.ray);
  std::vector<RTCRay> single = rays;
  int blocked = 0;
  for (RTCRay& r : single) {
    rtcOccluded1(soup.scene, &ctx, &r);
    blocked += r.tfar < 0.0f;
  }
  ASSERT_GT(blocked, 200);
  ASSERT_LT(blocked, 800);
  forEveryWidthAndCount(soup.device, [&](int width, std::size_t n) {
    std::vector<RTCRay> packed = rays;
    occludedInPackets(soup.scene, &ctx, width, packed.data(), n);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const float want = i < n ? single[i].tfar : rays[i].tfar;
      EXPECT_EQ(std::memcmp(&packed[i].tfar, &want, sizeof(float)), 0) << "width " << width << " n " << n << " ray " << i;
    }
  });
}

}  // namespace
}  // namespace leo::render
