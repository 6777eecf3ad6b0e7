#pragma once
// An RGB albedo (linear sRGB, as a glTF file's base colour) as a smooth reflectance spectrum, the
// low-dimensional space of Jakob & Hanika (2019, "A Low-Dimensional Function Space for Efficient
// Spectral Upsampling", Computer Graphics Forum 38(2)): R(λ) = s(c₀t² + c₁t + c₂) with
// s(x) = ½ + x / (2√(1 + x²)) and t the wavelength scaled to [0, 1] over 360–830 nm. Such spectra
// lie in (0, 1), have at most one extremum, and are flat for a grey. The three coefficients are
// found so that the spectrum under D65 (sRGB's white, assets/spectra/illuminant_cie_d65.csv), seen
// by the CIE 1931 observer, gives the albedo back: Gauss–Newton on the CIELAB difference, walked
// from mid-grey to the albedo in small steps so that each solve starts near its answer. This is
// the solve for one albedo (a material's constant one, in a fraction of a millisecond); a
// texture's texels need the paper's precomputed cube of coefficients, whose entries are this
// solve started from their neighbours'.
//
// sRGB's primaries take D65 to (1, 1, 1) with the standard's rounded white; the tabulated D65 and
// observer give a white a few parts in 10⁴ off it, so albedos are matched relative to the tables'
// own white: a constant reflectance ρ is the albedo (ρ, ρ, ρ) exactly.
#include <Eigen/Core>

#include "leo/render/spectra/spectrum.h"

namespace leo::render {

struct UpsampledReflectance {
  Eigen::Vector3d coefficients = Eigen::Vector3d::Zero();  // c₀, c₁, c₂ over t ∈ [0, 1]
  double delta_e = 0.0;                                    // CIE76 ΔE between the albedo and the spectrum's colour (< 1e-3)
  double at(double nm) const;
  // Sampled every nm over 360–830, for the spectral tables' integrals.
  Spectrum spectrum() const;
};

// Throws OptionError("albedo", ...) unless every component is in [0, 1]. The whole sRGB cube lies in
// this space, its corners too (the paper's finding; the tests check it).
UpsampledReflectance upsampleLinearSrgb(const Eigen::Vector3d& rgb);

// A reflectance's linear sRGB under D65, relative to the tables' white (the inverse of the above).
Eigen::Vector3d linearSrgbOfReflectance(const Spectrum& reflectance);

}  // namespace leo::render
