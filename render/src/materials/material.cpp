#include "leo/render/materials/material.h"

#include <fmt/format.h>

#include <cmath>

#include "leo/core/error.h"
#include "leo/render/sampling.h"
#include "leo/core/angle.h"

namespace leo::render {
namespace {

class Lambertian final : public Material {
 public:
  explicit Lambertian(const Rgb& albedo) : albedo_(albedo) {}
  bool isDiffuse() const override { return true; }
  Rgb eval(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const override {
    return wo.z() > 0 && wi.z() > 0 ? Rgb(albedo_ / M_PI) : Rgb::Zero();
  }
  double pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const override { return wo.z() > 0 ? cosineHemispherePdf(wi.z()) : 0.0; }
  std::optional<BsdfSample> sample(const Eigen::Vector3d& wo, const Eigen::Vector3d& u) const override {
    if (wo.z() <= 0) return std::nullopt;
    const Eigen::Vector3d wi = sampleCosineHemisphere(u[1], u[2]);
    if (wi.z() <= 0) return std::nullopt;
    return BsdfSample{wi, albedo_ / M_PI, cosineHemispherePdf(wi.z())};
  }

 private:
  Rgb albedo_;
};

// Trowbridge–Reitz (GGX) microfacets with anisotropic roughness and visible-normal sampling
// (Heitz 2018, "Sampling the GGX Distribution of Visible Normals").
class Ggx {
 public:
  Ggx(double ax, double ay)
      : ax_(std::max(ax, 1e-4)),
        ay_(std::max(ay, 1e-4)),
        inv_ax2_(1.0 / (ax_ * ax_)),
        inv_ay2_(1.0 / (ay_ * ay_)),
        inv_pi_axay_(1.0 / (M_PI * ax_ * ay_)) {}
  bool effectivelySmooth() const { return std::max(ax_, ay_) < 1e-3; }
  double D(const Eigen::Vector3d& wm) const {
    const double c2 = wm.z() * wm.z();
    if (c2 <= 0.0) return 0.0;
    const double e = wm.x() * wm.x() * inv_ax2_ + wm.y() * wm.y() * inv_ay2_ + c2;
    return inv_pi_axay_ / (e * e);
  }
  double lambda(const Eigen::Vector3d& w) const {
    const double c2 = w.z() * w.z();
    const double s2 = std::max(0.0, 1.0 - c2);
    if (s2 == 0.0) return 0.0;
    const double a2_tan2 = (w.x() * w.x() * ax_ * ax_ + w.y() * w.y() * ay_ * ay_) / c2;
    return 0.5 * (std::sqrt(1.0 + a2_tan2) - 1.0);
  }
  double G1(const Eigen::Vector3d& w) const { return 1.0 / (1.0 + lambda(w)); }
  double G(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const { return 1.0 / (1.0 + lambda(wo) + lambda(wi)); }
  double visibleNormalPdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wm) const {
    return G1(wo) * std::max(0.0, wo.dot(wm)) * D(wm) / wo.z();
  }
  Eigen::Vector3d sampleVisibleNormal(const Eigen::Vector3d& wo, double u1, double u2) const {
    const Eigen::Vector3d vh = unit(Eigen::Vector3d(ax_ * wo.x(), ay_ * wo.y(), wo.z()));
    const double lensq = vh.x() * vh.x() + vh.y() * vh.y();
    const Eigen::Vector3d t1 = lensq > 0 ? Eigen::Vector3d(-vh.y(), vh.x(), 0) / std::sqrt(lensq) : Eigen::Vector3d(1, 0, 0);
    const Eigen::Vector3d t2 = vh.cross(t1);
    const double r = std::sqrt(u1);
    const Eigen::Vector2d cs = cosSinTwoPi(u2);
    const double p1 = r * cs.x();
    const double s = 0.5 * (1.0 + vh.z());
    const double p2 = (1.0 - s) * std::sqrt(std::max(0.0, 1.0 - p1 * p1)) + s * r * cs.y();
    const Eigen::Vector3d nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
    return unit(Eigen::Vector3d(ax_ * nh.x(), ay_ * nh.y(), std::max(1e-12, nh.z())));
  }

 private:
  double ax_, ay_;
  double inv_ax2_, inv_ay2_, inv_pi_axay_;  // divisions are most of a glossy vertex's arithmetic
};

Eigen::Vector3d reflect(const Eigen::Vector3d& wo, const Eigen::Vector3d& n) { return -wo + 2.0 * wo.dot(n) * n; }

class Conductor final : public Material {
 public:
  Conductor(const Rgb& n, const Rgb& k, double ax, double ay) : n_(n), k_(k), ggx_(ax, ay) {}
  bool isDelta() const override { return ggx_.effectivelySmooth(); }
  Rgb eval(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const override {
    if (isDelta() || wo.z() <= 0 || wi.z() <= 0) return Rgb::Zero();
    return evalAt(wo, wi, unit(wo + wi));
  }
  double pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const override {
    if (isDelta() || wo.z() <= 0 || wi.z() <= 0) return 0.0;
    const Eigen::Vector3d wm = unit(wo + wi);
    return ggx_.visibleNormalPdf(wo, wm) / (4.0 * wo.dot(wm));
  }
  std::optional<BsdfSample> sample(const Eigen::Vector3d& wo, const Eigen::Vector3d& u) const override {
    if (wo.z() <= 0) return std::nullopt;
    if (isDelta()) {
      const Eigen::Vector3d wi(-wo.x(), -wo.y(), wo.z());
      return BsdfSample{wi, fresnelConductor(wi.z(), n_, k_) / wi.z(), 1.0, true};
    }
    const Eigen::Vector3d wm = ggx_.sampleVisibleNormal(wo, u[1], u[2]);
    const Eigen::Vector3d wi = reflect(wo, wm);
    if (wi.z() <= 0) return std::nullopt;
    const double p = ggx_.visibleNormalPdf(wo, wm) / (4.0 * wo.dot(wm));
    if (!(p > 0)) return std::nullopt;
    // The sampled microfacet normal is the half vector: no need to find it again from wo + wi.
    return BsdfSample{wi, evalAt(wo, wi, wm), p};
  }

 private:
  Rgb evalAt(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi, const Eigen::Vector3d& wm) const {
    return ggx_.D(wm) * ggx_.G(wo, wi) / (4.0 * wo.z() * wi.z()) * fresnelConductor(wo.dot(wm), n_, k_);
  }
  Rgb n_, k_;
  Ggx ggx_;
};

// Retroreflective sheeting: a lobe of width retro_lobe_deg around the direction light came from
// (a normalised Phong lobe about wo, so it integrates to at most retro_reflectance), under a glossy
// clear coat (GGX with Schlick Fresnel).
class Retroreflector final : public Material {
 public:
  explicit Retroreflector(const MaterialDesc& d)
      : rho_(d.retro_reflectance), f0_(d.specular_reflectance), coat_(d.specular_roughness, d.specular_roughness) {
    // Half-maximum of cos^e at the lobe half-width: cos(w)^e = 1/2.
    exponent_ = std::log(0.5) / std::log(std::cos(radiansFromDegrees(d.retro_lobe_deg)));
    coat_weight_ = f0_ / (f0_ + rho_ + 1e-12);
  }
  Rgb eval(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const override {
    if (wo.z() <= 0 || wi.z() <= 0) return Rgb::Zero();
    return Rgb::Constant(retroValue(wo, wi) + coatValue(wo, wi));
  }
  double pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const override {
    if (wo.z() <= 0 || wi.z() <= 0) return 0.0;
    return (1.0 - coat_weight_) * lobePdf(wo, wi) + coat_weight_ * coatPdf(wo, wi);
  }
  std::optional<BsdfSample> sample(const Eigen::Vector3d& wo, const Eigen::Vector3d& u) const override {
    if (wo.z() <= 0) return std::nullopt;
    Eigen::Vector3d wi;
    if (u[0] < coat_weight_) {
      wi = reflect(wo, coat_.sampleVisibleNormal(wo, u[1], u[2]));
    } else {
      wi = Frame3::fromNormal(wo).toWorld(samplePhong(u[1], u[2]));
    }
    if (wi.z() <= 0) return std::nullopt;
    const double p = pdf(wo, wi);
    if (!(p > 0)) return std::nullopt;
    return BsdfSample{wi, eval(wo, wi), p};
  }

 private:
  Eigen::Vector3d samplePhong(double u1, double u2) const {
    const double c = std::pow(u1, 1.0 / (exponent_ + 1.0));
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    const Eigen::Vector2d cs = cosSinTwoPi(u2);
    return {s * cs.x(), s * cs.y(), c};
  }
  double lobePdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const {
    const double c = wo.dot(wi);
    return c > 0 ? (exponent_ + 1.0) / (2.0 * M_PI) * std::pow(c, exponent_) : 0.0;
  }
  double retroValue(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const {
    // Reciprocal (symmetric in wo, wi); f cos θi integrates to ≤ rho over the hemisphere.
    return rho_ * lobePdf(wo, wi) / std::max(wi.z(), wo.z());
  }
  double coatValue(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const {
    const Eigen::Vector3d wm = (wo + wi).normalized();
    const double c = std::max(0.0, wo.dot(wm));
    const double fresnel = f0_ + (1.0 - f0_) * std::pow(1.0 - c, 5.0);
    return coat_.D(wm) * coat_.G(wo, wi) * fresnel / (4.0 * wo.z() * wi.z());
  }
  double coatPdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const {
    const Eigen::Vector3d wm = (wo + wi).normalized();
    const double c = wo.dot(wm);
    return c > 0 ? coat_.visibleNormalPdf(wo, wm) / (4.0 * c) : 0.0;
  }
  double rho_, f0_, exponent_, coat_weight_;
  Ggx coat_;
};

std::string num(double v) { return fmt::format("{}", v); }

}  // namespace

Rgb fresnelConductor(double cos_theta_i, const Rgb& n, const Rgb& k) {
  // The exact unpolarised reflectance from air, in real arithmetic (the complex-valued form costs
  // several complex divisions and square roots per channel on every glossy bounce). With
  // a² + b² = |η² − sin²θ| and a = Re √(η² − sin²θ):
  const double c = std::clamp(cos_theta_i, 0.0, 1.0), cos2 = c * c, sin2 = 1.0 - cos2;
  const Rgb n2 = n * n, k2 = k * k;
  const Rgb t0 = n2 - k2 - sin2;
  const Rgb a2b2 = (t0 * t0 + 4.0 * n2 * k2).sqrt();
  const Rgb a = (0.5 * (a2b2 + t0)).max(0.0).sqrt();
  const Rgb t1 = a2b2 + cos2, t2 = 2.0 * c * a;
  const Rgb t3 = cos2 * a2b2 + sin2 * sin2, t4 = t2 * sin2;
  // r_s = (t1 - t2) / (t1 + t2) and r_p = r_s (t3 - t4) / (t3 + t4), so (r_s + r_p) / 2 is
  // r_s t3 / (t3 + t4): one division instead of two.
  return (t1 - t2) * t3 / ((t1 + t2) * (t3 + t4));
}

void metalIndex(const std::string& metal, Rgb& n, Rgb& k) {
  // Complex index at 650 / 550 / 450 nm (R, G, B). Al: Rakić 1998; Au and Ag: Johnson & Christy 1972.
  if (metal == "Al") {
    n << 1.49, 0.96, 0.62;
    k << 7.82, 6.69, 5.47;
  } else if (metal == "Au") {
    n << 0.166, 0.43, 1.38;
    k << 3.15, 2.46, 1.92;
  } else if (metal == "Ag") {
    n << 0.14, 0.12, 0.13;
    k << 4.15, 3.34, 2.49;
  } else {
    throw OptionError("metal", "one of Al, Au, Ag", metal);
  }
}

void MaterialDesc::check() const {
  if ((albedo < 0.0).any() || (albedo > 1.0).any()) throw OptionError("albedo_rgb", "values in [0, 1]", "a value outside");
  if (!(roughness_u >= 0.0 && roughness_u <= 1.0)) throw OptionError("roughness_u", "a number in [0, 1]", num(roughness_u));
  if (!(roughness_v >= 0.0 && roughness_v <= 1.0)) throw OptionError("roughness_v", "a number in [0, 1]", num(roughness_v));
  if (!(retro_reflectance >= 0.0 && retro_reflectance <= 1.0))
    throw OptionError("retro_reflectance", "a number in [0, 1]", num(retro_reflectance));
  if (!(retro_lobe_deg > 0.0 && retro_lobe_deg < 45.0)) throw OptionError("retro_lobe_deg", "an angle in (0, 45)", num(retro_lobe_deg));
  if (!(specular_reflectance >= 0.0 && specular_reflectance + retro_reflectance <= 1.0))
    throw OptionError("specular_reflectance", "a number >= 0 with specular + retro reflectance <= 1", num(specular_reflectance));
  if (!(specular_roughness > 0.0 && specular_roughness <= 1.0))
    throw OptionError("specular_roughness", "a number in (0, 1]", num(specular_roughness));
  if (kind == Kind::kConductor) {
    Rgb n, k;
    metalIndex(metal, n, k);
  }
  if (!(normal_scale >= 0.0 && normal_scale <= 10.0)) throw OptionError("normal_scale", "a number in [0, 10]", num(normal_scale));
  if (!(uv_scale > 0.0 && uv_scale <= 1e4)) throw OptionError("uv_scale", "a number in (0, 1e4]", num(uv_scale));
}

std::unique_ptr<Material> createMaterial(const MaterialDesc& d) {
  d.check();
  switch (d.kind) {
    case MaterialDesc::Kind::kLambertian: return std::make_unique<Lambertian>(d.albedo);
    case MaterialDesc::Kind::kConductor: {
      Rgb n, k;
      metalIndex(d.metal, n, k);
      return std::make_unique<Conductor>(n, k, d.roughness_u, d.roughness_v);
    }
    case MaterialDesc::Kind::kRetroreflector: return std::make_unique<Retroreflector>(d);
  }
  return nullptr;
}

}  // namespace leo::render
