#include "leo/render/camera_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "leo/core/error.h"
#include "option_error.h"

namespace leo::render {
namespace {

CameraIntrinsics distortedDavis() {
  CameraIntrinsics c = davis346WithLens("4.5mm");
  c.distortion = {-0.28, 0.09, -0.012, 0.0008, -0.0005};  // a typical wide-angle calibration
  c.principal_point_px = Eigen::Vector2d(175.3, 127.9);
  return c;
}

TEST(CameraModel, Davis346LensPresetsGiveTheDatasheetFieldOfView) {
  const CameraModel cam(davis346WithLens("4.5mm"));
  EXPECT_NEAR(cam.fx(), 243.24, 0.01);
  const double hfov_deg = 2.0 * std::atan(346 * 18.5e-6 / 2 / 4.5e-3) * 180.0 / M_PI;
  EXPECT_NEAR(hfov_deg, 70.8, 0.05);
  EXPECT_NEAR(CameraModel(davis346WithLens("6mm")).fx(), 6.0e-3 / 18.5e-6, 1e-9);
  EXPECT_NEAR(CameraModel(davis346WithLens("12mm")).fx(), 12.0e-3 / 18.5e-6, 1e-9);
  EXPECT_DOUBLE_EQ(cam.principalPoint().x(), 172.5);
  EXPECT_DOUBLE_EQ(cam.principalPoint().y(), 129.5);
  EXPECT_THROW(davis346WithLens("8mm"), OptionError);
}

TEST(CameraModel, ProjectUnprojectRoundTrip) {
  const CameraModel cam(distortedDavis());
  for (double u = 0; u < 346; u += 17.3)
    for (double v = 0; v < 260; v += 13.1) {
      const Eigen::Vector3d p = cam.unproject({u, v}, 0.7);
      EXPECT_NEAR(p.z(), 0.7, 1e-15);
      EXPECT_LT((cam.project(p) - Eigen::Vector2d(u, v)).norm(), 1e-6);
      const Eigen::Vector3d d = cam.rayDirection({u, v});
      EXPECT_NEAR(d.norm(), 1.0, 1e-12);
      EXPECT_LT((cam.project(d) - Eigen::Vector2d(u, v)).norm(), 1e-6);
    }
}

TEST(CameraModel, DistortionRoundTripOverTheWholeImageBelowMicroPixel) {
  const CameraModel cam(distortedDavis());
  double worst = 0.0;
  for (int v = 0; v < 260; v += 2)
    for (int u = 0; u < 346; u += 2) {
      const Eigen::Vector2d px(u, v);
      worst = std::max(worst, (cam.distortPixel(cam.undistortPixel(px)) - px).norm());
    }
  EXPECT_LT(worst, 1e-6);
}

TEST(CameraModel, NoDistortionIsThePinhole) {
  const CameraModel cam(davis346WithLens("4.5mm"));
  const Eigen::Vector3d p(0.1, -0.05, 0.6);
  EXPECT_LT((cam.project(p) - cam.projectPinhole(p)).norm(), 1e-12);
  EXPECT_NEAR(cam.project(p).x(), 172.5 + 243.2432432 * 0.1 / 0.6, 1e-6);
  EXPECT_FALSE(cam.projectInFront({0, 0, -1}).has_value());
}

TEST(CameraModel, CheckNamesTheBadField) {
  CameraIntrinsics c;
  c.f_number = -2;
  const OptionError e = leo::testing::optionErrorFrom([&] { c.check(); });
  EXPECT_EQ(e.field(), "f_number");
  EXPECT_STREQ(e.what(), "key 'f_number': expected a number in [0.5, 64], got -2");
  c = CameraIntrinsics{};
  c.distortion.k2 = 40;
  EXPECT_EQ(leo::testing::optionErrorFrom([&] { c.check(); }).field(), "distortion.k2");
}

}  // namespace
}  // namespace leo::render
