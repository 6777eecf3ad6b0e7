// Textures and normal maps against analytic shading, and the open shutter against exact coverage.
#include <gtest/gtest.h>

#include <cmath>

#include "leo/core/error.h"
#include "leo/core/image_file.h"
#include "leo/render/color.h"
#include "leo/render/textures/texture_library.h"
#include "render_scene_helpers.h"
#include "temp_dir.h"

namespace leo::render {
namespace {
using testing::lambert;
using testing::meanRadiance;
using testing::poseAt;

constexpr double kLux = 130000.0;

// A 20 × 20 m Lambertian plane in z = 0 under a delta sun from `to_sun`, its material given.
SceneDescription sunlitPlane(const MaterialDesc& m, const Eigen::Vector3d& to_sun = Eigen::Vector3d::UnitZ()) {
  SceneDescription d;
  d.materials.push_back(m);
  d.shapes.push_back({"plane", makeRectangle(20.0, 20.0), 0, 1, ""});
  SunDesc sun;
  sun.direction_to_sun_world = to_sun.normalized();
  sun.illuminance_lux = kLux;
  sun.angular_diameter_deg = 0.0;
  d.suns.push_back(sun);
  return d;
}

double luminanceAt(const Scene& scene, const Eigen::Vector2d& xy, int n = 2000) {
  const Eigen::Vector3d target(xy.x(), xy.y(), 0.0), eye = target + Eigen::Vector3d(0.05, 0.03, 1.0);
  return luminance(meanRadiance(*scene.at({}), eye, target - eye, n));
}

std::string writeFloatTexture(const leo::testing::TempDir& dir, const std::string& name, int w, int h, const std::vector<float>& rgb) {
  const auto path = dir.path() / name;
  writeImageAtomically(path, {w, h, 3, PixelType::kFloat, {}, false}, rgb.data());
  return path.string();
}

TEST(Textures, AlbedoTextureScalesLambertianRadianceTexelByTexel) {
  // A 2 × 2 linear checker (0.2, 0.8 / 0.8, 0.2): each 10 m quadrant shades at ρE/π of its texel.
  leo::testing::TempDir dir;
  const std::vector<float> checker{0.2f, 0.2f, 0.2f, 0.8f, 0.8f, 0.8f, 0.8f, 0.8f, 0.8f, 0.2f, 0.2f, 0.2f};
  MaterialDesc m = lambert(1.0);
  m.albedo_texture = writeFloatTexture(dir, "checker.exr", 2, 2, checker);
  const Scene scene(sunlitPlane(m));
  // uv (0, 0) is the (-x, +y) corner, so texel (0, 0) is the upper-left quadrant.
  EXPECT_NEAR(luminanceAt(scene, {-5.0, 5.0}) / (0.2 * kLux / M_PI), 1.0, 0.005);
  EXPECT_NEAR(luminanceAt(scene, {5.0, 5.0}) / (0.8 * kLux / M_PI), 1.0, 0.005);
  EXPECT_NEAR(luminanceAt(scene, {-5.0, -5.0}) / (0.8 * kLux / M_PI), 1.0, 0.005);
  EXPECT_NEAR(luminanceAt(scene, {5.0, -5.0}) / (0.2 * kLux / M_PI), 1.0, 0.005);
  // The factor multiplies the material's own albedo.
  MaterialDesc half = m;
  half.albedo = Rgb::Constant(0.5);
  EXPECT_NEAR(luminanceAt(Scene(sunlitPlane(half)), {5.0, 5.0}) / (0.4 * kLux / M_PI), 1.0, 0.005);
}

TEST(Textures, EightBitTexturesAreDecodedFromSrgbUnlessToldOtherwise) {
  leo::testing::TempDir dir;
  const std::vector<unsigned char> grey(4 * 4, 188);
  const auto path = dir.path() / "grey.png";
  writeImageAtomically(path, {4, 4, 1, PixelType::kUint8, {}, false}, grey.data());
  MaterialDesc m = lambert(1.0);
  m.albedo_texture = path.string();
  const double srgb = srgbToLinear(188.0 / 255.0);
  EXPECT_NEAR(srgb, 0.5029, 1e-4);
  EXPECT_NEAR(luminanceAt(Scene(sunlitPlane(m)), {1.0, 2.0}) / (srgb * kLux / M_PI), 1.0, 0.005);
  m.albedo_texture_srgb = false;
  EXPECT_NEAR(luminanceAt(Scene(sunlitPlane(m)), {1.0, 2.0}) / (188.0 / 255.0 * kLux / M_PI), 1.0, 0.005);
}

TEST(Textures, NormalMapTiltsTheShadingNormalAlongTangentAndBitangent) {
  // A constant tangent-space normal tilted 30° towards +u (red) or up the image (green): a
  // Lambertian plane then shades with the cosine between that normal and the sun.
  leo::testing::TempDir dir;
  const double tilt = 30.0 * M_PI / 180.0;
  auto constantNormal = [&](const std::string& name, const Eigen::Vector3d& n) {
    std::vector<float> px;
    for (int i = 0; i < 4; ++i)
      for (int c = 0; c < 3; ++c) px.push_back(static_cast<float>(0.5 * (n[c] + 1.0)));
    return writeFloatTexture(dir, name, 2, 2, px);
  };
  MaterialDesc red = lambert(0.5), green = lambert(0.5);
  red.normal_texture = constantNormal("red.exr", {std::sin(tilt), 0.0, std::cos(tilt)});
  green.normal_texture = constantNormal("green.exr", {0.0, std::sin(tilt), std::cos(tilt)});
  const double full = 0.5 * kLux / M_PI;
  // The rectangle's +u is +x and "up the image" is +y.
  const Eigen::Vector3d sun_px(std::sin(tilt), 0.0, std::cos(tilt)), sun_mx(-std::sin(tilt), 0.0, std::cos(tilt));
  const Eigen::Vector3d sun_py(0.0, std::sin(tilt), std::cos(tilt));
  EXPECT_NEAR(luminanceAt(Scene(sunlitPlane(red, sun_px)), {0.5, 0.5}) / full, 1.0, 0.005);
  EXPECT_NEAR(luminanceAt(Scene(sunlitPlane(red, sun_mx)), {0.5, 0.5}) / full, std::cos(2 * tilt), 0.005);
  EXPECT_NEAR(luminanceAt(Scene(sunlitPlane(red, Eigen::Vector3d::UnitZ())), {0.5, 0.5}) / full, std::cos(tilt), 0.005);
  EXPECT_NEAR(luminanceAt(Scene(sunlitPlane(green, sun_py)), {0.5, 0.5}) / full, 1.0, 0.005);
  // Without a TANGENT the renderer derives one from the uvs: the same shading.
  SceneDescription d = sunlitPlane(red, sun_px);
  d.shapes[0].mesh.tangents.clear();
  EXPECT_NEAR(luminanceAt(Scene(std::move(d)), {0.5, 0.5}) / full, 1.0, 0.005);
}

TEST(Textures, BadTexturesAndMissingUvsFailNamingTheFileOrShape) {
  leo::testing::TempDir dir;
  MaterialDesc m = lambert(0.5);
  m.albedo_texture = (dir.path() / "nowhere.png").string();
  try {
    const Scene scene(sunlitPlane(m));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(m.albedo_texture + ": cannot read texture (", 0), 0u) << e.what();
  }
  const auto junk = dir.write("junk.png", "not a png");
  m.albedo_texture = junk.string();
  EXPECT_THROW(Scene{sunlitPlane(m)}, InputError);
  m.albedo_texture = writeFloatTexture(dir, "ok.exr", 1, 1, {0.5f, 0.5f, 0.5f});
  SceneDescription d = sunlitPlane(m);
  d.shapes[0].mesh.uvs.clear();
  try {
    const Scene scene(std::move(d));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "shape 'plane' has a textured material ('') but no texture coordinates");
  }
}

TEST(Shutter, OpenShutterAveragesCoverageOverTheExposure) {
  // A 1 m white square slides from x = -1 to x = +1 while the shutter is open, over a black plane a
  // metre below. A point at x0 is covered while the square's centre is within 0.5 m of it.
  SceneDescription d;
  d.materials.push_back(lambert(0.8));
  d.materials.push_back(lambert(0.0));
  d.shapes.push_back({"square", makeRectangle(1.0, 1.0), 0, 1, "slider"});
  d.shapes.push_back({"floor", transformed(makeRectangle(20.0, 20.0), poseAt({0, 0, -1})), 1, 2, ""});
  SunDesc sun;
  sun.direction_to_sun_world = Eigen::Vector3d::UnitZ();
  sun.illuminance_lux = kLux;
  sun.angular_diameter_deg = 0.0;
  d.suns.push_back(sun);
  const Scene scene(std::move(d));
  const auto instant = scene.during({{"slider", poseAt({-1, 0, 0})}}, {{"slider", poseAt({1, 0, 0})}}, 1e-3);
  ASSERT_TRUE(instant->hasShutter());
  const double lit = 0.8 * kLux / M_PI;
  for (const auto& [x0, fraction] : {std::pair{0.0, 0.5}, std::pair{0.9, 0.3}, std::pair{-1.4, 0.05}}) {
    const int n = 4000;
    Rgb sum = Rgb::Zero();
    for (int i = 0; i < n; ++i)
      sum += tracePath(*instant, {x0, 0.01, 2.0}, {0, 0, -1}, RenderOptions{}, 0, static_cast<std::uint64_t>(i), nullptr, (i + 0.5) / n);
    EXPECT_NEAR(luminance(sum / n) / lit, fraction, 0.002) << x0;
  }
  // The whole frame: pixels looking at x0 = 0 see the square half the time (stratified over 64
  // samples, so within a couple of strata), and the motion AOV spans the shutter.
  render::CameraIntrinsics ci;
  ci.width_px = 21, ci.height_px = 11, ci.focal_length_mm = 0.15;  // ±4 m across at 3 m
  const CameraModel camera(ci);
  Eigen::Isometry3d world_from_cam = poseAt({0, 0, 3}, Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix());
  RenderOptions o;
  o.samples_per_pixel = 64;
  o.max_depth = 2;
  const Frame f = renderFrame(*instant, camera, world_from_cam, o);
  const size_t centre = f.index(10, 5);
  EXPECT_NEAR(static_cast<double>(f.luminance[centre]) / lit, 0.5, 2.5 / 64.0);
  // The AOVs are at the opening, where the square is at x = -1; it moves 2 m in 1 ms.
  int seen = 0;
  for (size_t i = 0; i < f.object_id.size(); ++i)
    if (f.object_id[i] == 1) {
      ++seen;
      EXPECT_GT(std::hypot(f.motion_px_s[2 * i], f.motion_px_s[2 * i + 1]), 1e3f);
    }
  EXPECT_GT(seen, 0);
}

}  // namespace
}  // namespace leo::render
