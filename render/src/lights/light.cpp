#include "leo/render/lights/light.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "leo/core/error.h"
#include "leo/render/sampling.h"
#include "leo/core/angle.h"

namespace leo::render {
namespace {

std::string num(double v) { return fmt::format("{}", v); }

class Sun final : public Light {
 public:
  explicit Sun(const SunDesc& d) : dir_(d.direction_to_sun_world.normalized()), frame_(Frame3::fromNormal(dir_)) {
    const double half = radiansFromDegrees(0.5 * d.angular_diameter_deg);
    delta_ = half == 0.0;
    // 1 - cos θ as 2 sin²(θ/2): exact in double where the subtraction would keep ~5 digits.
    one_minus_cos_ = 2.0 * std::pow(std::sin(0.5 * half), 2);
    const double sin2 = std::pow(std::sin(half), 2);
    // E = ∫cone L cos θ dω = L π sin² θmax for a source centred on the normal.
    const Rgb tint = unitLuminanceTint(d.tint);
    radiance_ = delta_ ? Rgb(d.illuminance_lux * tint) : Rgb(d.illuminance_lux / (M_PI * sin2) * tint);
    illuminance_ = d.illuminance_lux;
    aperture_radius_ = d.aperture_radius_m;
    aperture_centre_ = d.aperture_target + d.aperture_distance_m * dir_;
  }
  std::optional<LightSample> sample(const Eigen::Vector3d& p, double u1, double u2) const override {
    const Eigen::Vector3d wi = delta_ ? dir_ : frame_.toWorld(sampleUniformCone(u1, u2, one_minus_cos_));
    double distance = std::numeric_limits<double>::infinity();
    if (aperture_radius_ > 0.0) {
      // The beam only exists where the direction, followed back, passes through the aperture.
      const double along = wi.dot(dir_);
      distance = (aperture_centre_ - p).dot(dir_) / along;
      if (!(distance > 0.0) || (p + distance * wi - aperture_centre_).squaredNorm() > aperture_radius_ * aperture_radius_)
        return std::nullopt;
    }
    return LightSample{wi, distance, radiance_, delta_ ? 1.0 : uniformConePdf(one_minus_cos_), delta_};
  }
  bool atInfinity() const override { return aperture_radius_ == 0.0; }
  std::vector<Eigen::Vector3d> emitterPolygon() const override {
    std::vector<Eigen::Vector3d> disc;
    if (aperture_radius_ == 0.0) return disc;
    constexpr int kSides = 128;
    // Circumscribed polygon, so the analytic disc used by sample() lies inside what rays can hit.
    const double r = aperture_radius_ / std::cos(M_PI / kSides);
    for (int i = 0; i < kSides; ++i) {
      const double a = 2.0 * M_PI * i / kSides;
      disc.push_back(aperture_centre_ + r * (std::cos(a) * frame_.t + std::sin(a) * frame_.b));
    }
    return disc;
  }
  double pdf(const Eigen::Vector3d&, const Eigen::Vector3d& wi, const Eigen::Vector3d&) const override {
    return !delta_ && inCone(wi) ? uniformConePdf(one_minus_cos_) : 0.0;
  }
  Rgb radiance(const Eigen::Vector3d& wi, const Eigen::Vector3d&) const override { return !delta_ && inCone(wi) ? radiance_ : Rgb::Zero(); }
  double power(double r) const override {
    const double beam = aperture_radius_ > 0.0 ? std::min(r, aperture_radius_) : r;
    return illuminance_ * M_PI * beam * beam;
  }
  double illuminanceEstimateLux(const Eigen::Vector3d& p, const Eigen::Vector3d& n) const override {
    const double facing = n.dot(dir_);
    if (facing <= 0.0) return 0.0;
    if (aperture_radius_ > 0.0) {
      // Outside the beam (its radius grown by the cone's spread over the distance) nothing arrives.
      const Eigen::Vector3d from_centre = p - aperture_centre_;
      const double behind = -from_centre.dot(dir_);
      if (behind <= 0.0) return 0.0;
      const double spread = behind * std::sqrt(2.0 * one_minus_cos_);
      if ((from_centre + behind * dir_).norm() > aperture_radius_ + spread) return 0.0;
    }
    return illuminance_ * facing;
  }

 private:
  bool inCone(const Eigen::Vector3d& wi) const {
    // Compare 1 - cos via the chord, which keeps precision for tiny cones.
    return (wi.normalized() - dir_).squaredNorm() * 0.5 <= one_minus_cos_;
  }
  Eigen::Vector3d dir_;
  Frame3 frame_;
  bool delta_;
  double one_minus_cos_, illuminance_, aperture_radius_;
  Eigen::Vector3d aperture_centre_;
  Rgb radiance_;
};

// A one-sided emitting rectangle; subclasses say how radiance depends on the emission angle.
class RectLight : public Light {
 public:
  RectLight(const Eigen::Isometry3d& world_from_light, double w, double h) {
    centre_ = world_from_light.translation();
    half_x_ = world_from_light.linear().col(0) * (0.5 * w);
    half_y_ = world_from_light.linear().col(1) * (0.5 * h);
    normal_ = world_from_light.linear().col(2).normalized();
    area_ = w * h;
  }
  std::optional<LightSample> sample(const Eigen::Vector3d& p, double u1, double u2) const override {
    const Eigen::Vector3d q = centre_ + (2 * u1 - 1) * half_x_ + (2 * u2 - 1) * half_y_;
    const Eigen::Vector3d d = q - p;
    const double dist2 = d.squaredNorm(), dist = std::sqrt(dist2);
    const Eigen::Vector3d wi = d * (1.0 / dist);
    const double cos_l = -wi.dot(normal_);
    if (cos_l <= 0.0) return std::nullopt;
    const Rgb l = emitted(cos_l);
    if ((l <= 0.0).all()) return std::nullopt;
    return LightSample{wi, dist, l, dist2 / (cos_l * area_)};
  }
  double pdf(const Eigen::Vector3d& p, const Eigen::Vector3d& wi, const Eigen::Vector3d& hit) const override {
    const double cos_l = -wi.dot(normal_);
    if (cos_l <= 0.0) return 0.0;
    return (hit - p).squaredNorm() / (cos_l * area_);
  }
  Rgb radiance(const Eigen::Vector3d& wi, const Eigen::Vector3d&) const override {
    const double cos_l = -wi.dot(normal_);
    return cos_l > 0.0 ? emitted(cos_l) : Rgb::Zero();
  }
  std::vector<Eigen::Vector3d> emitterPolygon() const override {
    return {centre_ - half_x_ - half_y_, centre_ + half_x_ - half_y_, centre_ + half_x_ + half_y_, centre_ - half_x_ + half_y_};
  }
  double illuminanceEstimateLux(const Eigen::Vector3d& p, const Eigen::Vector3d& n) const override {
    // The rectangle as its centre and corners, each a fifth of its area: a point that sees only an
    // edge of it is still given a share. Distances below the rectangle's size are held there.
    double e = 0.0;
    const Eigen::Vector3d points[5] = {centre_, centre_ + half_x_ + half_y_, centre_ + half_x_ - half_y_, centre_ - half_x_ + half_y_,
                                       centre_ - half_x_ - half_y_};
    for (const Eigen::Vector3d& q : points) {
      const Eigen::Vector3d d = q - p;
      const double dist2 = std::max(d.squaredNorm(), area_), dist = std::sqrt(d.squaredNorm());
      if (!(dist > 0.0)) continue;
      const double cos_r = n.dot(d) / dist, cos_l = -d.dot(normal_) / dist;
      if (cos_r <= 0.0 || cos_l <= 0.0) continue;
      e += luminance(emitted(cos_l)) * cos_l * cos_r * 0.2 * area_ / dist2;
    }
    return e;
  }

 protected:
  virtual Rgb emitted(double cos_l) const = 0;
  Eigen::Vector3d centre_, half_x_, half_y_, normal_;
  double area_;
};

class Panel final : public RectLight {
 public:
  explicit Panel(const PanelDesc& d)
      : RectLight(d.world_from_light, d.width_m, d.height_m), l_(d.luminanceCdM2() * unitLuminanceTint(d.tint)) {}
  double power(double) const override { return M_PI * luminance(l_) * area_; }
  bool wide() const override { return true; }

 private:
  Rgb emitted(double) const override { return l_; }
  Rgb l_;
};

class Spot final : public RectLight {
 public:
  explicit Spot(const SpotDesc& d)
      : RectLight(d.world_from_light, d.width_m, d.height_m),
        intensity_(d.intensityCd() * unitLuminanceTint(d.tint)),
        cos_beam_(std::cos(radiansFromDegrees(0.5 * d.beam_angle_deg))),
        beam_half_(radiansFromDegrees(0.5 * d.beam_angle_deg)) {}
  double power(double) const override { return luminance(intensity_) * 2.0 * M_PI * (1.0 - std::cos(beam_half_)); }

 private:
  // Constant intensity I inside the beam: L = I / (A cos θ), so L A cos θ = I.
  Rgb emitted(double cos_l) const override { return cos_l >= cos_beam_ ? Rgb(intensity_ / (area_ * cos_l)) : Rgb::Zero(); }
  Rgb intensity_;
  double cos_beam_, beam_half_;
};

void checkTint(const Rgb& tint) { (void)unitLuminanceTint(tint); }

}  // namespace

void SunDesc::check() const {
  if (!(illuminance_lux > 0.0)) throw OptionError("illuminance_lux", "a number > 0", num(illuminance_lux));
  if (!(angular_diameter_deg >= 0.0 && angular_diameter_deg < 90.0))
    throw OptionError("angular_diameter_deg", "an angle in [0, 90)", num(angular_diameter_deg));
  if (!(direction_to_sun_world.norm() > 0.0)) throw OptionError("direction_to_sun_world", "a non-zero vector", "[0, 0, 0]");
  if (!(aperture_radius_m >= 0.0)) throw OptionError("aperture_radius_m", "a number >= 0", num(aperture_radius_m));
  if (aperture_radius_m > 0.0 && !(aperture_distance_m > 0.0))
    throw OptionError("distance_m", "a number > 0 for a lamp with an aperture", num(aperture_distance_m));
  checkTint(tint);
}
void PanelDesc::check() const {
  if (!(width_m > 0.0)) throw OptionError("width_m", "a number > 0", num(width_m));
  if (!(height_m > 0.0)) throw OptionError("height_m", "a number > 0", num(height_m));
  if (!(emission.scale >= 0.0)) throw OptionError("scale", "a factor >= 0", num(emission.scale));
  const bool illuminance = emission.stated == PanelEmission::Stated::kIlluminance;
  // An illuminance of 0 would have no luminance to give it; a luminance or flux of 0 is a dark panel.
  if (!(illuminance ? emission.value > 0.0 : emission.value >= 0.0))
    throw OptionError(emissionKey(emission.stated), illuminance ? "a number > 0" : "a number >= 0", num(emission.value));
  if (illuminance) {
    try {
      (void)luminanceCdM2();
    } catch (const OptionError&) {
      throw OptionError("world_from_light", "a panel that lights the point its illuminance is stated at (in front of it, facing it)",
                        "one that does not");
    }
  }
  checkTint(tint);
}
double PanelDesc::luminanceCdM2() const {
  double luminance = emission.value;
  if (emission.stated == PanelEmission::Stated::kIlluminance) {
    luminance = panelLuminanceForIlluminance(*this, emission.probe_point_world, emission.probe_normal_world, emission.value);
  } else if (emission.stated == PanelEmission::Stated::kFlux) {
    luminance = panelLuminanceFromFlux(emission.value, width_m, height_m);
  }
  return luminance * emission.scale;
}
void SpotDesc::check() const {
  if (!(width_m > 0.0)) throw OptionError("width_m", "a number > 0", num(width_m));
  if (!(height_m > 0.0)) throw OptionError("height_m", "a number > 0", num(height_m));
  if (!(emission.value >= 0.0)) throw OptionError(emissionKey(emission.stated), "a number >= 0", num(emission.value));
  if (!(beam_angle_deg > 0.0 && beam_angle_deg < 180.0)) throw OptionError("beam_angle_deg", "an angle in (0, 180)", num(beam_angle_deg));
  checkTint(tint);
}

double panelLuminanceFromFlux(double flux_lm, double width_m, double height_m) { return flux_lm / (M_PI * width_m * height_m); }

double panelLuminanceForIlluminance(const PanelDesc& panel, const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                                    double illuminance_lux) {
  // Midpoint quadrature of E = L ∫ cos θp cos θl / r² dA for L = 1; 256² cells are exact to well
  // under 0.1 % at bench distances (the panel subtends tens of degrees at most).
  constexpr int kCells = 256;
  const Eigen::Vector3d n_light = panel.world_from_light.linear().col(2).normalized();
  const Eigen::Vector3d n = normal.normalized();
  const double cell = panel.width_m * panel.height_m / (kCells * kCells);
  double e_unit = 0.0;
  for (int i = 0; i < kCells; ++i)
    for (int j = 0; j < kCells; ++j) {
      const Eigen::Vector3d q = panel.world_from_light * Eigen::Vector3d(((i + 0.5) / kCells - 0.5) * panel.width_m,
                                                                         ((j + 0.5) / kCells - 0.5) * panel.height_m, 0.0);
      const Eigen::Vector3d d = q - point;
      const double r2 = d.squaredNorm();
      const Eigen::Vector3d w = d / std::sqrt(r2);
      e_unit += std::max(0.0, w.dot(n)) * std::max(0.0, -w.dot(n_light)) / r2 * cell;
    }
  if (!(e_unit > 0.0))
    throw OptionError("illuminance_lux", "a point the panel lights (in front of it, facing it)", "a point in its shadow side");
  return illuminance_lux / e_unit;
}

const char* emissionKey(PanelEmission::Stated stated) {
  switch (stated) {
    case PanelEmission::Stated::kIlluminance: return "illuminance_lux";
    case PanelEmission::Stated::kFlux: return "flux_lm";
    case PanelEmission::Stated::kLuminance: break;
  }
  return "luminance_cd_m2";
}

const char* emissionKey(SpotEmission::Stated stated) { return stated == SpotEmission::Stated::kFlux ? "flux_lm" : "intensity_cd"; }

double SpotDesc::intensityCd() const {
  return emission.stated == SpotEmission::Stated::kFlux ? spotIntensityFromFlux(emission.value, beam_angle_deg) : emission.value;
}

double spotIntensityFromFlux(double flux_lm, double beam_angle_deg) {
  return flux_lm / (2.0 * M_PI * (1.0 - std::cos(radiansFromDegrees(0.5 * beam_angle_deg))));
}

std::unique_ptr<Light> createSun(const SunDesc& d) {
  d.check();
  return std::make_unique<Sun>(d);
}
std::unique_ptr<Light> createPanel(const PanelDesc& d) {
  d.check();
  return std::make_unique<Panel>(d);
}
std::unique_ptr<Light> createSpot(const SpotDesc& d) {
  d.check();
  return std::make_unique<Spot>(d);
}

}  // namespace leo::render
