#include "leo/render/lights/light.h"

#include <gtest/gtest.h>

#include "leo/core/error.h"
#include "option_error.h"

namespace leo::render {
namespace {

TEST(Lights, TintsKeepTheirLuminance) {
  EXPECT_NEAR(luminance(unitLuminanceTint(Rgb(0.2, 0.5, 1.0))), 1.0, 1e-12);
  const Rgb d65ish = blackbodyTint(6500.0);
  EXPECT_NEAR(luminance(d65ish), 1.0, 1e-12);
  EXPECT_NEAR(d65ish[0] / d65ish[2], 1.0, 0.12);  // 6500 K is near white in Rec.709
  const Rgb tungsten = blackbodyTint(2700.0);
  EXPECT_GT(tungsten[0], 2.0 * tungsten[2]);
  EXPECT_THROW(blackbodyTint(100.0), OptionError);
  EXPECT_THROW(unitLuminanceTint(Rgb::Zero()), OptionError);
}

TEST(Lights, PhotometricConversions) {
  EXPECT_NEAR(panelLuminanceFromFlux(M_PI * 0.25, 0.5, 0.5), 1.0, 1e-12);  // Φ = π L A
  EXPECT_NEAR(spotIntensityFromFlux(2 * M_PI, 180.0 - 1e-9), 1.0, 1e-6);   // hemisphere
  // A panel far away acts like a point: E ≈ L A / d² on axis.
  PanelDesc p;
  p.world_from_light.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  p.world_from_light.translation() = Eigen::Vector3d(0, 0, 10.0);
  p.width_m = p.height_m = 0.1;
  const double l = panelLuminanceForIlluminance(p, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0);
  EXPECT_NEAR(l * 0.01 / 100.0, 1.0, 1e-3);
  EXPECT_THROW(panelLuminanceForIlluminance(p, Eigen::Vector3d(0, 0, 20), Eigen::Vector3d::UnitZ(), 1.0), OptionError);
}

// A description carries the brightness as stated; it resolves once, to what the conversions give,
// and a study's factor scales the result.
TEST(Lights, StatedEmissionsResolveToTheirLuminanceAndIntensity) {
  PanelDesc p;
  p.world_from_light.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  p.world_from_light.translation() = Eigen::Vector3d(0, 0, 2.0);
  p.emission = {PanelEmission::Stated::kIlluminance, 8178.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()};
  const double from_lux = panelLuminanceForIlluminance(p, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 8178.0);
  EXPECT_EQ(p.luminanceCdM2(), from_lux);
  // The illuminance it gives there, measured by the panel light itself: E = ∫ L cos θ dω.
  const auto light = createPanel(p);
  constexpr double kRelativeTolerance = 1e-9;
  EXPECT_NEAR(luminance(light->radiance(Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, 2.0))), from_lux, kRelativeTolerance * from_lux);
  p.emission.scale = 0.5;
  EXPECT_EQ(p.luminanceCdM2(), from_lux * 0.5);
  p.emission = {PanelEmission::Stated::kFlux, 100.0};
  EXPECT_EQ(p.luminanceCdM2(), panelLuminanceFromFlux(100.0, p.width_m, p.height_m));
  p.emission = PanelEmission::luminance(42.0);
  EXPECT_EQ(p.luminanceCdM2(), 42.0);
  SpotDesc spot;
  EXPECT_EQ(spot.intensityCd(), 300.0);  // the co-located light's default, stated once
  spot.emission = {SpotEmission::Stated::kFlux, 50.0};
  EXPECT_EQ(spot.intensityCd(), spotIntensityFromFlux(50.0, spot.beam_angle_deg));
}

TEST(Lights, AnIlluminanceStatedWhereThePanelCannotLightIsRefused) {
  PanelDesc p;  // at the origin facing +z
  p.emission = {PanelEmission::Stated::kIlluminance, 100.0, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::UnitZ()};
  EXPECT_STREQ(
      leo::testing::optionErrorFrom([&] { p.check(); }).what(),
      "key 'world_from_light': expected a panel that lights the point its illuminance is stated at (in front of it, facing it), got one "
      "that does not");
  p.emission = {PanelEmission::Stated::kIlluminance, -1.0};
  EXPECT_STREQ(leo::testing::optionErrorFrom([&] { p.check(); }).what(), "key 'illuminance_lux': expected a number > 0, got -1");
}

TEST(Lights, SunConeSamplesStayInTheDiskAndCarryItsRadiance) {
  SunDesc s;
  s.direction_to_sun_world = Eigen::Vector3d(0.1, 0.2, 1.0);
  const auto sun = createSun(s);
  const double half = 0.5 * 0.533 * M_PI / 180.0;
  for (double u : {0.0, 0.3, 0.999999}) {
    const auto ls = sun->sample(Eigen::Vector3d::Zero(), u, 0.7);
    ASSERT_TRUE(ls);
    EXPECT_LE(std::acos(std::min(1.0, ls->wi.dot(s.direction_to_sun_world.normalized()))), half * (1 + 1e-6));
    EXPECT_NEAR(luminance(ls->radiance), 1.91e9, 0.01e9);  // REFERENCE.md disk luminance at 130 klx
  }
  const double omega = 2 * M_PI * (1 - std::cos(half));
  EXPECT_NEAR(sun->pdf({}, s.direction_to_sun_world.normalized(), {}), 1.0 / omega, 1e-6 / omega);
  EXPECT_EQ(sun->pdf({}, Eigen::Vector3d::UnitX(), {}), 0.0);
}

TEST(Lights, BadDescriptionsNameTheField) {
  SunDesc s;
  s.illuminance_lux = -5;
  EXPECT_STREQ(leo::testing::optionErrorFrom([&] { createSun(s); }).what(), "key 'illuminance_lux': expected a number > 0, got -5");
  SpotDesc spot;
  spot.beam_angle_deg = 200;
  EXPECT_THROW(createSpot(spot), OptionError);
}

}  // namespace
}  // namespace leo::render
