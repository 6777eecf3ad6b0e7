#pragma once
// Light at the photodiode in the silicon's units, until the renderer is spectral: a sensor-plane
// lux taken as all at 555 nm (1 lx = 1/683 W/m², 4.09e15 photons/(s·m²)), and the photocurrent
// I = E · photons per lux · area · quantum efficiency · e. The DVS pixel (dvs.h) and the APS
// (aps.h) convert with the same constants.
namespace leo::eventcam {

// Photons per second per square metre per lux at 555 nm: 1 / (683 lm/W · h c / 555 nm).
inline constexpr double kPhotonsPerLumenSecond = 1.0 / (683.0 * 6.62607015e-34 * 299792458.0 / 555e-9);
inline constexpr double kElementaryChargeC = 1.602176634e-19;
inline constexpr double kFemtoampere = 1e-15;
inline constexpr double kSquareMetresPerSquareMicrometre = 1e-12;

// The photocurrent one sensor-plane lux makes in a photodiode of this area and quantum efficiency.
inline constexpr double photocurrentPerLuxFa(double area_um2, double quantum_efficiency) {
  return kPhotonsPerLumenSecond * area_um2 * kSquareMetresPerSquareMicrometre * quantum_efficiency * kElementaryChargeC / kFemtoampere;
}

}  // namespace leo::eventcam
