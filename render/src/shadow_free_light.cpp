#include "leo/render/shadow_free_light.h"

#include <cmath>

namespace leo::render {
namespace {

double radicalInverse(unsigned base, unsigned k) {
  double inv = 1.0 / base, f = inv, r = 0.0;
  for (; k > 0; k /= base, f *= inv) r += f * static_cast<double>(k % base);
  return r;
}

double wrap(double u) { return u - std::floor(u); }

}  // namespace

Rgb shadowFreeSurfaceLight(const std::vector<std::unique_ptr<Light>>& lights, const ShadowFreeVertex& v, int samples,
                           const Eigen::Vector2d& light_shift, const Eigen::Vector3d& bsdf_shift) {
  Rgb sum = Rgb::Zero();
  if (samples <= 0) return sum;
  for (int k = 0; k < samples; ++k) {
    const auto ku = static_cast<unsigned>(k);
    const double stratum = (k + 0.5) / samples, r2 = radicalInverse(2, ku);
    // Light samples, each light on its own.
    for (const auto& light : lights) {
      if (!light->hasSurface()) continue;
      const auto ls = light->sample(v.p, wrap(stratum + light_shift.x()), wrap(r2 + light_shift.y()));
      if (!ls || ls->wi.dot(v.ng) <= 0.0) continue;
      const Eigen::Vector3d wi = v.frame.toLocal(ls->wi);
      const Rgb f = v.tint * v.material->eval(v.wo, wi) * std::abs(wi.z());
      if (!(f > 0.0).any()) continue;
      sum += f * ls->radiance / (ls->pdf + v.material->pdf(v.wo, wi));
    }
    // BSDF directions, each tested against every light.
    const auto bs = v.material->sample(v.wo, Eigen::Vector3d(wrap(stratum + bsdf_shift.x()), wrap(r2 + bsdf_shift.y()),
                                                               wrap(radicalInverse(3, ku) + bsdf_shift.z())));
    if (!bs || bs->delta) continue;
    const Eigen::Vector3d wi_world = v.frame.toWorld(bs->wi).normalized();
    if (wi_world.dot(v.ng) <= 0.0) continue;
    const Rgb f = v.tint * bs->f * std::abs(bs->wi.z());
    for (const auto& light : lights) {
      if (!light->hasSurface()) continue;
      const auto q = light->surfaceHit(v.p, wi_world);
      if (!q) continue;
      const Rgb le = light->radiance(wi_world, *q);
      if (!(le > 0.0).any()) continue;
      sum += f * le / (light->pdf(v.p, wi_world, *q) + bs->pdf);
    }
  }
  return sum / samples;
}

}  // namespace leo::render
