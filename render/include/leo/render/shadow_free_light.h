#pragma once
// The light a glossy surface reflects from the lamps that have a surface (the Earthshine panels, the
// lamp beside the camera), as if nothing stood between them: many samples and no rays.
//
// The foil reflects the panels through a lobe a few degrees wide (GGX α 0.06–0.12) while each panel
// spans some twenty degrees, so most foil pixels see a panel's edge inside the lobe: a light sample
// lands in the lobe or outside it, a BSDF sample on the panel or off it, and four such pairs a pixel
// leave the foil the noisiest part of the frame (rel. sd 0.18 at 4 spp, all of it the panels' light;
// the foil then took the adaptive sampler's cap of 32 samples). The reflection integral of an
// unshadowed rectangle needs no ray, only BSDF and light evaluations, so many samples of it are
// cheap; the shadow rays the path sends anyway then only subtract the light they find blocked
// (a control variate: Heitz, Hill and McGuire 2018 split shading from shadows the same way, with
// an analytic unshadowed term and a ratio estimate that is biased; the difference here keeps the
// estimate unbiased). Where nothing blocks a lamp, its share is this function's alone.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "leo/render/color.h"
#include "leo/render/lights/light.h"
#include "leo/render/materials/material.h"
#include "leo/render/sampling.h"

namespace leo::render {

struct ShadowFreeVertex {
  const Material* material;
  Frame3 frame;           // shading frame
  Eigen::Vector3d p, ng;  // world point and geometric normal (reflection only: wi · ng > 0)
  Eigen::Vector3d wo;     // local
  Rgb tint;
};

// Σ over lights with hasSurface() of ∫ f(wo, wi) |cos θi| L(wi) dωi, each estimated with `samples`
// light samples and `samples` BSDF directions (shared by the lights) combined by the balance
// heuristic. The point sets are Hammersley's, shifted by the given uniforms (Cranley–Patterson),
// so the estimate is unbiased for uniform shifts and stratified within a call.
Rgb shadowFreeSurfaceLight(const std::vector<std::unique_ptr<Light>>& lights, const ShadowFreeVertex& v, int samples,
                           const Eigen::Vector2d& light_shift, const Eigen::Vector3d& bsdf_shift);

}  // namespace leo::render
