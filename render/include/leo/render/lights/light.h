#pragma once
// Lights, specified photometrically and converted to radiance where they are created, so the
// integrator only ever sees radiance (cd/m² × unit-luminance tint).
//   sun:   collimated source of illuminance_lux (on the plane normal to it) and angular diameter;
//          a cone of uniform radiance E / (π sin² θ), or a delta direction when the diameter is 0.
//   panel: one-sided Lambertian rectangle (diffuser) of luminance_cd_m2.
//   spot:  small one-sided rectangle beside the camera with constant intensity_cd inside its beam.
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "leo/render/color.h"

namespace leo::render {

struct SunDesc {
  Eigen::Vector3d direction_to_sun_world = Eigen::Vector3d::UnitZ();
  double illuminance_lux = 130000.0;
  double angular_diameter_deg = 0.533;
  Rgb tint = Rgb::Ones();  // scaled to unit luminance
  // A lab sun is a collimated lamp inside the room: its beam leaves a disc-shaped aperture of this
  // radius, this far from `aperture_target` along the sun direction. 0: a true sun at infinity.
  double aperture_radius_m = 0.0;
  double aperture_distance_m = 0.0;
  Eigen::Vector3d aperture_target = Eigen::Vector3d::Zero();
  void check() const;
};

// A rectangle centred at world_from_light's origin, spanning ±width/2 along its x and ±height/2 along
// its y, emitting towards +z.
struct PanelDesc {
  Eigen::Isometry3d world_from_light = Eigen::Isometry3d::Identity();
  double width_m = 0.3, height_m = 0.3;
  double luminance_cd_m2 = 1000.0;
  Rgb tint = Rgb::Ones();
  void check() const;
};

struct SpotDesc {
  Eigen::Isometry3d world_from_light = Eigen::Isometry3d::Identity();
  double width_m = 0.05, height_m = 0.05;
  double intensity_cd = 1000.0;
  double beam_angle_deg = 60.0;  // full angle
  Rgb tint = Rgb::Ones();
  void check() const;
};

// Photometric conversions done where lights are created.
double panelLuminanceFromFlux(double flux_lm, double width_m, double height_m);  // Φ = π L A
// The luminance a panel needs so that a surface at `point` facing `normal` receives illuminance_lux.
double panelLuminanceForIlluminance(const PanelDesc& panel_at_unit_luminance, const Eigen::Vector3d& point,
                                    const Eigen::Vector3d& normal, double illuminance_lux);
double spotIntensityFromFlux(double flux_lm, double beam_angle_deg);  // Φ = I · 2π(1 − cos(beam/2))

struct LightSample {
  Eigen::Vector3d wi;   // towards the light
  double distance;      // to the sampled point (infinity for the sun)
  Rgb radiance;
  double pdf;           // solid angle (1 for a delta light)
  bool delta = false;
};

class Light {
 public:
  virtual ~Light() = default;
  virtual std::optional<LightSample> sample(const Eigen::Vector3d& p, double u1, double u2) const = 0;
  // Solid-angle density with which sample() would pick direction wi from p (0 for delta lights);
  // for area lights the hit point on the light is given.
  virtual double pdf(const Eigen::Vector3d& p, const Eigen::Vector3d& wi, const Eigen::Vector3d& hit_on_light) const = 0;
  // Radiance leaving the light towards -wi (seen from p along wi), hitting it at hit_on_light.
  virtual Rgb radiance(const Eigen::Vector3d& wi, const Eigen::Vector3d& hit_on_light) const = 0;
  // Luminous power estimate for light selection (scene_radius bounds the sun's footprint).
  virtual double power(double scene_radius_m) const = 0;
  // True for a sun at infinity: found by rays that leave the scene.
  virtual bool atInfinity() const { return false; }
  // The emitting surface in world coordinates (rectangles, a lamp's aperture), added to the scene so
  // BSDF-sampled rays can hit it; empty for lights at infinity.
  virtual std::vector<Eigen::Vector3d> emitterPolygon() const { return {}; }
};

std::unique_ptr<Light> createSun(const SunDesc& d);
std::unique_ptr<Light> createPanel(const PanelDesc& d);
std::unique_ptr<Light> createSpot(const SpotDesc& d);

}  // namespace leo::render
