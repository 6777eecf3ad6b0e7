// Each sampled BSDF against its own density (chi-square on a (cos θ, φ) histogram, pbrt-v4
// bsdfs_test style), and against energy conservation.
#include <gtest/gtest.h>

#include <complex>

#include <cmath>

#include "leo/core/error.h"
#include "leo/core/rng.h"
#include "leo/render/materials/material.h"
#include "chi_square.h"
#include "option_error.h"

namespace leo::render {
namespace {

constexpr int kThetaBins = 16, kPhiBins = 32;

using leo::testing::chiSquareTail;

struct ChiSquareResult {
  double p_value;
  int dof;
};

ChiSquareResult chiSquare(const Material& m, const Eigen::Vector3d& wo, int samples, std::uint64_t seed) {
  std::vector<double> observed(kThetaBins * kPhiBins + 1, 0.0), expected(observed.size(), 0.0);
  RandomSequence rng(seed, RngStream::kTest);
  for (int i = 0; i < samples; ++i) {
    const auto s = m.sample(wo, {rng.uniform(), rng.uniform(), rng.uniform()});
    if (!s) {
      observed.back() += 1;
      continue;
    }
    const double c = std::clamp(s->wi.z(), 0.0, 1.0 - 1e-12);
    double phi = std::atan2(s->wi.y(), s->wi.x());
    if (phi < 0) phi += 2 * M_PI;
    const int bt = std::min(kThetaBins - 1, static_cast<int>(c * kThetaBins));
    const int bp = std::min(kPhiBins - 1, static_cast<int>(phi / (2 * M_PI) * kPhiBins));
    observed[static_cast<size_t>(bt * kPhiBins + bp)] += 1;
  }
  // ∫ pdf dω over each bin, dω = d(cos θ) dφ, by a 12 × 12 midpoint rule per bin.
  constexpr int kSub = 12;
  double mass = 0.0;
  for (int bt = 0; bt < kThetaBins; ++bt)
    for (int bp = 0; bp < kPhiBins; ++bp) {
      double integral = 0.0;
      for (int i = 0; i < kSub; ++i)
        for (int j = 0; j < kSub; ++j) {
          const double c = (bt + (i + 0.5) / kSub) / kThetaBins;
          const double phi = (bp + (j + 0.5) / kSub) / kPhiBins * 2 * M_PI;
          const double s = std::sqrt(1 - c * c);
          integral += m.pdf(wo, {s * std::cos(phi), s * std::sin(phi), c});
        }
      integral *= (1.0 / kThetaBins) * (2 * M_PI / kPhiBins) / (kSub * kSub);
      expected[static_cast<size_t>(bt * kPhiBins + bp)] = integral * samples;
      mass += integral;
    }
  expected.back() = std::max(0.0, 1.0 - mass) * samples;
  // Pool bins with fewer than 5 expected counts.
  double chi2 = 0.0, pooled_obs = 0.0, pooled_exp = 0.0;
  int bins = 0;
  for (size_t i = 0; i < observed.size(); ++i) {
    if (expected[i] < 5.0) {
      pooled_obs += observed[i], pooled_exp += expected[i];
      continue;
    }
    chi2 += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
    ++bins;
  }
  if (pooled_exp >= 5.0) {
    chi2 += (pooled_obs - pooled_exp) * (pooled_obs - pooled_exp) / pooled_exp;
    ++bins;
  } else if (pooled_obs > 10.0 * std::max(1.0, pooled_exp)) {
    return {0.0, bins};  // samples where the density says there should be none
  }
  return {chiSquareTail(chi2, bins - 1), bins - 1};
}

// Directional albedo ∫ f cos θi dω by importance sampling (mean, standard error).
std::pair<double, double> albedo(const Material& m, const Eigen::Vector3d& wo, int n) {
  RandomSequence rng(77, RngStream::kTest);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const auto s = m.sample(wo, {rng.uniform(), rng.uniform(), rng.uniform()});
    const double v = s ? (s->f * std::abs(s->wi.z()) / s->pdf).maxCoeff() : 0.0;
    sum += v, sum2 += v * v;
  }
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n)};
}

std::vector<std::pair<std::string, MaterialDesc>> sampledMaterials() {
  MaterialDesc lambert;
  MaterialDesc ggx;
  ggx.kind = MaterialDesc::Kind::kConductor;
  ggx.roughness_u = ggx.roughness_v = 0.3;
  MaterialDesc aniso = ggx;
  aniso.roughness_u = 0.1, aniso.roughness_v = 0.45;
  MaterialDesc retro;
  retro.kind = MaterialDesc::Kind::kRetroreflector;
  retro.retro_lobe_deg = 12.0;  // wide enough for the histogram to resolve the lobe
  retro.specular_reflectance = 0.1, retro.specular_roughness = 0.3;
  return {{"lambertian", lambert}, {"ggx_isotropic", ggx}, {"ggx_anisotropic", aniso}, {"retroreflector", retro}};
}

TEST(BsdfSampling, ChiSquareAgreesWithEveryDensity) {
  const std::vector<Eigen::Vector3d> views{Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d(0.5, 0.2, 0.8).normalized(),
                                           Eigen::Vector3d(-0.7, 0.5, 0.3).normalized()};
  // 12 tests at a family-wise level of 1 %.
  const double threshold = 1.0 - std::pow(0.99, 1.0 / 12.0);
  std::uint64_t seed = 1;
  for (const auto& [name, desc] : sampledMaterials()) {
    const auto m = createMaterial(desc);
    for (const auto& wo : views) {
      const ChiSquareResult r = chiSquare(*m, wo, 400000, seed++);
      EXPECT_GT(r.p_value, threshold) << name << " wo = " << wo.transpose() << " dof " << r.dof;
      EXPECT_GT(r.dof, 8) << name;
    }
  }
}

TEST(BsdfSampling, NoBsdfReflectsMoreThanArrives) {
  for (const auto& [name, desc] : sampledMaterials()) {
    const auto m = createMaterial(desc);
    for (double cos_o : {1.0, 0.7, 0.3, 0.05}) {
      const Eigen::Vector3d wo(std::sqrt(1 - cos_o * cos_o), 0.0, cos_o);
      const auto [a, err] = albedo(*m, wo, 200000);
      EXPECT_LE(a, 1.0 + 4 * err) << name << " cos θo = " << cos_o;
    }
  }
  MaterialDesc white;
  white.albedo = Rgb::Ones();
  EXPECT_NEAR(albedo(*createMaterial(white), {0, 0, 1}, 10000).first, 1.0, 1e-12);
}

TEST(BsdfSampling, ConductorMatchesFresnelAndSmoothLimitIsAMirror) {
  Rgb n, k;
  metalIndex("Al", n, k);
  EXPECT_NEAR(luminance(fresnelConductor(1.0, n, k)), 0.92, 0.01);  // REFERENCE.md
  EXPECT_NEAR(fresnelConductor(0.0, n, k).maxCoeff(), 1.0, 1e-9);   // grazing
  // The real-arithmetic form equals the textbook complex Fresnel equations for every metal and angle.
  for (const char* metal : {"Al", "Au", "Ag"}) {
    metalIndex(metal, n, k);
    for (double c = 0.0; c <= 1.0; c += 1.0 / 64) {
      const Rgb r = fresnelConductor(c, n, k);
      for (int i = 0; i < 3; ++i) {
        const std::complex<double> eta(n[i], k[i]);
        const std::complex<double> cos_t = std::sqrt(1.0 - (1.0 - c * c) / (eta * eta));
        const double rp = std::norm((eta * c - cos_t) / (eta * c + cos_t)), rs = std::norm((c - eta * cos_t) / (c + eta * cos_t));
        EXPECT_NEAR(r[i], 0.5 * (rp + rs), 1e-12) << metal << " cos " << c;
      }
    }
  }
  metalIndex("Al", n, k);
  MaterialDesc mirror;
  mirror.kind = MaterialDesc::Kind::kConductor;
  mirror.roughness_u = mirror.roughness_v = 0.0;
  const auto m = createMaterial(mirror);
  EXPECT_TRUE(m->isDelta());
  const Eigen::Vector3d wo = Eigen::Vector3d(0.3, -0.2, 0.9).normalized();
  const auto s = m->sample(wo, {0.5, 0.5, 0.5});
  ASSERT_TRUE(s);
  EXPECT_LT((s->wi - Eigen::Vector3d(-wo.x(), -wo.y(), wo.z())).norm(), 1e-12);
  EXPECT_NEAR((s->f * s->wi.z()).maxCoeff(), fresnelConductor(wo.z(), n, k).maxCoeff(), 1e-12);
}

TEST(BsdfSampling, RetroreflectorSendsLightBackWhereItCameFrom) {
  MaterialDesc retro;
  retro.kind = MaterialDesc::Kind::kRetroreflector;
  const auto m = createMaterial(retro);
  const Eigen::Vector3d wo = Eigen::Vector3d(0.5, 0.0, 0.8).normalized();
  const Eigen::Vector3d mirror(-wo.x(), -wo.y(), wo.z());
  EXPECT_GT(m->eval(wo, wo).maxCoeff(), 50.0 * m->eval(wo, mirror).maxCoeff());
}

TEST(Materials, BadParametersAreNamed) {
  MaterialDesc m;
  m.kind = MaterialDesc::Kind::kConductor;
  m.metal = "Cu";
  EXPECT_STREQ(leo::testing::optionErrorFrom([&] { createMaterial(m); }).what(), "key 'metal': expected one of Al, Au, Ag, got Cu");
  m.metal = "Al";
  m.roughness_u = 2.0;
  EXPECT_THROW(createMaterial(m), OptionError);
}

}  // namespace
}  // namespace leo::render
