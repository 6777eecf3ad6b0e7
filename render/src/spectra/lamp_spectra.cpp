#include "leo/render/spectra/lamp_spectra.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <stdexcept>

#include "leo/core/error.h"
#include "leo/render/spectra/photometry.h"
#include "leo/render/spectra/spectrum_csv.h"

namespace leo::render {
namespace {

const Spectrum& table(const char* file) { return shippedSpectrumTable(file).column("relative_power"); }

// a / Y(a) · (1 − w) + b / Y(b) · w on their common grid.
Spectrum mixAtEqualLuminance(const Spectrum& a, const Spectrum& b, double w) {
  if (a.nm() != b.nm()) throw std::logic_error("mixAtEqualLuminance: the tables' grids differ");
  const double ya = integrateProduct({&a, &cieYBar()}), yb = integrateProduct({&b, &cieYBar()});
  std::vector<double> v(a.nm().size());
  for (size_t i = 0; i < v.size(); ++i) v[i] = (1.0 - w) * a.values()[i] / ya + w * b.values()[i] / yb;
  return Spectrum(a.nm(), std::move(v));
}

Spectrum phosphorWhiteAt(double kelvin) {
  const Spectrum& b4 = table("led_cie_b4.csv");
  const Spectrum& b5 = table("led_cie_b5.csv");
  // The CCT rises with B5's share: bisect for it.
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (correlatedColourTemperatureK(mixAtEqualLuminance(b4, b5, mid)) < kelvin ? lo : hi) = mid;
  }
  return mixAtEqualLuminance(b4, b5, 0.5 * (lo + hi));
}

Spectrum blueDie() {
  const Spectrum& rgb = table("led_cie_rgb1.csv");
  constexpr double kTroughNm = 475.0;
  std::vector<double> nm, v;
  for (size_t i = 0; i < rgb.nm().size() && rgb.nm()[i] <= kTroughNm; ++i) nm.push_back(rgb.nm()[i]), v.push_back(rgb.values()[i]);
  v.back() = 0.0;  // the die's edge: nothing past the trough
  return Spectrum(std::move(nm), std::move(v));
}

}  // namespace

std::vector<std::string> lampSpectrumPresets() { return {"ls1200d", "p60c_blue", "cie_led_b4", "cie_led_b5", "cie_led_rgb1"}; }

Spectrum lampSpectrum(const std::string& preset) {
  if (preset == "ls1200d") {
    static const Spectrum ls1200d = phosphorWhiteAt(5600.0);  // 60 bisection steps: once a process
    return ls1200d;
  }
  if (preset == "p60c_blue") return blueDie();
  if (preset == "cie_led_b4") return table("led_cie_b4.csv");
  if (preset == "cie_led_b5") return table("led_cie_b5.csv");
  if (preset == "cie_led_rgb1") return table("led_cie_rgb1.csv");
  throw OptionError("spectrum", fmt::format("one of {}", fmt::join(lampSpectrumPresets(), ", ")), preset);
}

}  // namespace leo::render
