// RGB albedos as smooth spectra (Jakob & Hanika 2019) against what they must be: a grey is flat and
// exact, every in-gamut albedo comes back from its spectrum, the spectra are reflectances with at
// most one extremum, D65 is D65, and a bad albedo is named.
#include "leo/render/spectra/rgb_upsampling.h"

#include <gtest/gtest.h>

#include <cmath>

#include "leo/core/error.h"
#include "leo/core/rng.h"
#include "leo/render/spectra/photometry.h"
#include "leo/render/spectra/spectrum_csv.h"

namespace leo::render {
namespace {

// The shipped D65 has sRGB's white point and its correlated colour temperature (CIE: 0.3127,
// 0.3290; about 6504 K).
TEST(RgbUpsampling, TheShippedD65IsSrgbsWhite) {
  const Spectrum& d65 = shippedSpectrumTable("illuminant_cie_d65.csv").column("relative_power");
  const Eigen::Vector2d xy = chromaticityXy(d65);
  EXPECT_NEAR(xy.x(), 0.3127, 3e-4);
  EXPECT_NEAR(xy.y(), 0.3290, 3e-4);
  EXPECT_NEAR(correlatedColourTemperatureK(d65), 6504.0, 15.0);
  EXPECT_DOUBLE_EQ(d65.at(560.0), 100.0);
}

TEST(RgbUpsampling, AGreyIsFlatAndComesBackExactly) {
  for (double rho : {0.0, 0.04, 0.18, 0.5, 0.9, 1.0}) {
    const UpsampledReflectance u = upsampleLinearSrgb(Eigen::Vector3d::Constant(rho));
    EXPECT_EQ(u.coefficients[0], 0.0);
    EXPECT_EQ(u.coefficients[1], 0.0);
    for (double nm : {360.0, 455.5, 700.0, 830.0}) EXPECT_NEAR(u.at(nm), rho, 1e-15) << rho << " at " << nm;
    const Eigen::Vector3d back = linearSrgbOfReflectance(u.spectrum());
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(back[c], rho, 1e-12) << rho;
  }
}

// At most one extremum: the sign of the slope changes at most once over 360-830 nm.
int slopeSignChanges(const UpsampledReflectance& u) {
  int changes = 0;
  double last = 0.0;
  for (double nm = 361.0; nm <= 830.0; nm += 1.0) {
    const double slope = u.at(nm) - u.at(nm - 1.0);
    if (std::abs(slope) < 1e-12) continue;
    if (last != 0.0 && (slope > 0.0) != (last > 0.0)) ++changes;
    last = slope;
  }
  return changes;
}

TEST(RgbUpsampling, EveryInGamutAlbedoComesBackFromItsSpectrum) {
  RandomSequence rng(11, RngStream::kTest);
  std::vector<Eigen::Vector3d> albedos = {{0.9, 0.7, 0.3}, {0.25, 0.35, 0.8}, {0.6, 0.3, 0.1}, {0.05, 0.5, 0.05}, {0.95, 0.05, 0.05}};
  for (int i = 0; i < 40; ++i) albedos.emplace_back(rng.uniform(0.02, 0.98), rng.uniform(0.02, 0.98), rng.uniform(0.02, 0.98));
  for (const Eigen::Vector3d& rgb : albedos) {
    const UpsampledReflectance u = upsampleLinearSrgb(rgb);
    EXPECT_LT(u.delta_e, 1e-3) << rgb.transpose();
    const Eigen::Vector3d back = linearSrgbOfReflectance(u.spectrum());
    EXPECT_LT((back - rgb).cwiseAbs().maxCoeff(), 1e-4) << rgb.transpose() << " came back " << back.transpose();
    EXPECT_LE(slopeSignChanges(u), 1) << rgb.transpose();
    for (double nm = 360.0; nm <= 830.0; nm += 10.0) {
      EXPECT_GT(u.at(nm), 0.0);
      EXPECT_LT(u.at(nm), 1.0);
    }
  }
  // sRGB's whole gamut lies in this space (as the paper finds): its primaries and the cube's corners
  // too, though no flat stretch of the spectrum is 0 or 1.
  for (const Eigen::Vector3d& corner :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(0, 1, 1),
        Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(0, 0, 0.5)}) {
    const UpsampledReflectance u = upsampleLinearSrgb(corner);
    EXPECT_LT(u.delta_e, 1e-3) << corner.transpose();
    EXPECT_LT((linearSrgbOfReflectance(u.spectrum()) - corner).cwiseAbs().maxCoeff(), 1e-4) << corner.transpose();
  }
  const UpsampledReflectance red = upsampleLinearSrgb({1.0, 0.0, 0.0});
  EXPECT_GT(red.at(650.0), 0.99);
  EXPECT_LT(red.at(450.0), 0.02);
}

TEST(RgbUpsampling, AnAlbedoOutsideZeroToOneIsNamed) {
  for (const Eigen::Vector3d& bad : {Eigen::Vector3d(1.2, 0.5, 0.5), Eigen::Vector3d(-0.1, 0.5, 0.5), Eigen::Vector3d(NAN, 0.5, 0.5)}) {
    try {
      upsampleLinearSrgb(bad);
      ADD_FAILURE() << bad.transpose();
    } catch (const OptionError& e) {
      EXPECT_EQ(e.field(), "albedo");
      EXPECT_EQ(e.expected(), "linear sRGB components in [0, 1]");
    }
  }
  try {
    upsampleLinearSrgb({1.2, 0.5, 0.5});
  } catch (const OptionError& e) {
    EXPECT_STREQ(e.what(), "key 'albedo': expected linear sRGB components in [0, 1], got [1.2, 0.5, 0.5]");
  }
}

}  // namespace
}  // namespace leo::render
