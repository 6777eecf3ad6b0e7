#pragma once
// Lights, specified photometrically and converted to radiance where they are created, so the
// integrator only ever sees radiance (cd/m² × unit-luminance tint).
//   sun:   collimated source of illuminance_lux (on the plane normal to it) and angular diameter;
//          a cone of uniform radiance E / (π sin² θ), or a delta direction when the diameter is 0.
//   panel: one-sided Lambertian rectangle (diffuser), its brightness stated as a luminance, as the
//          illuminance it gives at a point, or as its flux (PanelEmission).
//   spot:  small one-sided rectangle beside the camera with constant intensity inside its beam,
//          stated as that intensity or as its flux (SpotEmission).
// What the user stated is what a description carries (a study scales it); the conversion to
// radiance happens once, in the light's constructor.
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
struct PanelEmission {
  enum class Stated { kLuminance, kIlluminance, kFlux };
  Stated stated = Stated::kLuminance;
  double value = 1000.0;  // cd/m², lx or lm
  // kIlluminance: the value holds on a surface at this point facing this normal.
  Eigen::Vector3d probe_point_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d probe_normal_world = Eigen::Vector3d::UnitZ();
  // A study's factor on the stated brightness (applied to the luminance it resolves to).
  double scale = 1.0;
  static PanelEmission luminance(double cd_m2) { return {Stated::kLuminance, cd_m2}; }
};

struct PanelDesc {
  Eigen::Isometry3d world_from_light = Eigen::Isometry3d::Identity();
  double width_m = 0.3, height_m = 0.3;
  PanelEmission emission;
  Rgb tint = Rgb::Ones();
  void check() const;
  double luminanceCdM2() const;  // what the emission resolves to on this panel
};

struct SpotEmission {
  enum class Stated { kIntensity, kFlux };
  Stated stated = Stated::kIntensity;
  double value = 300.0;  // cd or lm
};

struct SpotDesc {
  Eigen::Isometry3d world_from_light = Eigen::Isometry3d::Identity();
  double width_m = 0.05, height_m = 0.05;
  SpotEmission emission;
  double beam_angle_deg = 60.0;  // full angle
  Rgb tint = Rgb::Ones();
  void check() const;
  double intensityCd() const;  // what the emission resolves to in this beam
};

// The key each stated quantity goes by, in configs and in check()'s errors.
const char* emissionKey(PanelEmission::Stated stated);  // luminance_cd_m2, illuminance_lux, flux_lm
const char* emissionKey(SpotEmission::Stated stated);   // intensity_cd, flux_lm

// The photometric conversions the descriptions resolve with.
double panelLuminanceFromFlux(double flux_lm, double width_m, double height_m);  // Φ = π L A
// The luminance a panel needs so that a surface at `point` facing `normal` receives illuminance_lux
// (its emission is not read).
double panelLuminanceForIlluminance(const PanelDesc& panel_at_unit_luminance, const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                                    double illuminance_lux);
double spotIntensityFromFlux(double flux_lm, double beam_angle_deg);  // Φ = I · 2π(1 − cos(beam/2))

struct LightSample {
  Eigen::Vector3d wi;  // towards the light
  double distance;     // to the sampled point (infinity for the sun)
  Rgb radiance;
  double pdf;  // solid angle (1 for a delta light)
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
  // A rough illuminance (lux) this light gives a surface at p facing n, shadows ignored: what picks
  // a light for a diffuse vertex (LightSampling::kEstimated). Zero only where it gives none.
  virtual double illuminanceEstimateLux(const Eigen::Vector3d& p, const Eigen::Vector3d& n) const = 0;
  // An emitter wide enough that what it gives a diffuse surface varies smoothly from pixel to
  // pixel, its shadows' penumbrae included (an Earthshine panel's 30 cm diffuser): the diffuse filter
  // averages it. The sun's disc and the small lamp by the camera draw sharp shadows and are not.
  virtual bool wide() const { return false; }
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
