#include "leo/render/spectra/rgb_upsampling.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <vector>

#include "leo/core/error.h"
#include "leo/render/spectra/photometry.h"
#include "leo/render/spectra/spectrum_csv.h"

namespace leo::render {
namespace {

constexpr double kLoNm = 360.0, kHiNm = 830.0;  // the paper's t ∈ [0, 1]

// XYZ of linear sRGB (IEC 61966-2-1, D65 white).
Eigen::Matrix3d xyzFromLinearSrgb() {
  Eigen::Matrix3d m;
  m << 0.4124564, 0.3575761, 0.1804375, 0.2126729, 0.7151522, 0.0721750, 0.0193339, 0.1191920, 0.9503041;
  return m;
}

// The observer's weights under D65 on a 1 nm grid over where both are tabulated, normalised so that
// a perfect white has Y = 1.
struct D65Observer {
  std::vector<double> nm, t, x, y, z;
  Eigen::Vector3d white;         // XYZ of reflectance 1
  Eigen::Matrix3d xyz_from_rgb;  // sRGB's matrix with its white moved to the tables' white
  Eigen::Matrix3d rgb_from_xyz;

  D65Observer() {
    const Spectrum& d65 = shippedSpectrumTable("illuminant_cie_d65.csv").column("relative_power");
    const double lo = std::max(d65.nm().front(), cieYBar().nm().front());
    const double hi = std::min(d65.nm().back(), cieYBar().nm().back());
    double norm = 0.0;
    for (double l = lo; l <= hi; l += 1.0) {
      const double s = d65.at(l);
      nm.push_back(l), t.push_back((l - kLoNm) / (kHiNm - kLoNm));
      x.push_back(s * cieXBar().at(l)), y.push_back(s * cieYBar().at(l)), z.push_back(s * cieZBar().at(l));
      norm += y.back();
    }
    for (auto* w : {&x, &y, &z})
      for (double& v : *w) v /= norm;
    white = xyzOf([](std::size_t) { return 1.0; });
    const Eigen::Matrix3d m = xyzFromLinearSrgb();
    xyz_from_rgb = white.cwiseQuotient(m * Eigen::Vector3d::Ones()).asDiagonal() * m;
    rgb_from_xyz = xyz_from_rgb.inverse();
  }

  template <class R>
  Eigen::Vector3d xyzOf(R reflectance) const {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double r = reflectance(i);
      sum += r * Eigen::Vector3d(x[i], y[i], z[i]);
    }
    return sum;
  }

  Eigen::Vector3d lab(const Eigen::Vector3d& xyz) const {
    auto f = [](double v) {
      constexpr double d = 6.0 / 29.0;
      return v > d * d * d ? std::cbrt(v) : v / (3.0 * d * d) + 4.0 / 29.0;
    };
    const double fx = f(xyz.x() / white.x()), fy = f(xyz.y() / white.y()), fz = f(xyz.z() / white.z());
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
  }
};

const D65Observer& observer() {
  static const D65Observer o;
  return o;
}

double sigmoid(double x) {
  if (std::isinf(x)) return x > 0.0 ? 1.0 : 0.0;
  return 0.5 + x / (2.0 * std::sqrt(1.0 + x * x));
}

Eigen::Vector3d labOfCoefficients(const Eigen::Vector3d& c) {
  const D65Observer& o = observer();
  return o.lab(o.xyzOf([&](std::size_t i) { return sigmoid((c[0] * o.t[i] + c[1]) * o.t[i] + c[2]); }));
}

// Gauss–Newton on the Lab residual from c, with step halving so the residual never grows.
Eigen::Vector3d solveFrom(Eigen::Vector3d c, const Eigen::Vector3d& target_lab) {
  constexpr int kIterations = 30;
  constexpr double kStepH = 1e-6, kDone = 1e-12;
  Eigen::Vector3d r = labOfCoefficients(c) - target_lab;
  for (int it = 0; it < kIterations && r.squaredNorm() > kDone; ++it) {
    Eigen::Matrix3d j;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d a = c, b = c;
      a[k] += kStepH, b[k] -= kStepH;
      j.col(k) = (labOfCoefficients(a) - labOfCoefficients(b)) / (2.0 * kStepH);
    }
    const Eigen::Vector3d step = j.colPivHouseholderQr().solve(-r);
    double scale = 1.0;
    for (; scale > 1e-4; scale *= 0.5) {
      const Eigen::Vector3d trial = c + scale * step;
      const Eigen::Vector3d tr = labOfCoefficients(trial) - target_lab;
      if (tr.allFinite() && tr.squaredNorm() < r.squaredNorm()) {
        c = trial, r = tr;
        break;
      }
    }
    if (scale <= 1e-4) break;  // no step reduces it: as close as this space gets
  }
  return c;
}

}  // namespace

double UpsampledReflectance::at(double nm) const {
  const double t = (nm - kLoNm) / (kHiNm - kLoNm);
  return sigmoid((coefficients[0] * t + coefficients[1]) * t + coefficients[2]);
}

Spectrum UpsampledReflectance::spectrum() const {
  return sampledEveryNanometre(kLoNm, kHiNm, [this](double nm) { return at(nm); });
}

UpsampledReflectance upsampleLinearSrgb(const Eigen::Vector3d& rgb) {
  if (!rgb.allFinite() || rgb.minCoeff() < 0.0 || rgb.maxCoeff() > 1.0)
    throw OptionError("albedo", "linear sRGB components in [0, 1]", fmt::format("[{}, {}, {}]", rgb[0], rgb[1], rgb[2]));
  UpsampledReflectance u;
  if (rgb[0] == rgb[1] && rgb[1] == rgb[2]) {  // a grey: flat, exactly
    const double rho = rgb[0];
    u.coefficients[2] = rho <= 0.0   ? -std::numeric_limits<double>::infinity()
                        : rho >= 1.0 ? std::numeric_limits<double>::infinity()
                                     : (2.0 * rho - 1.0) / (2.0 * std::sqrt(rho * (1.0 - rho)));
    return u;
  }
  const D65Observer& o = observer();
  const Eigen::Vector3d grey = Eigen::Vector3d::Constant(0.5);
  constexpr int kWalk = 24;  // from mid-grey (c = 0) to the albedo
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int k = 1; k <= kWalk; ++k) {
    const Eigen::Vector3d target = grey + (rgb - grey) * (static_cast<double>(k) / kWalk);
    c = solveFrom(c, o.lab(o.xyz_from_rgb * target));
  }
  u.coefficients = c;
  u.delta_e = (labOfCoefficients(c) - o.lab(o.xyz_from_rgb * rgb)).norm();
  return u;
}

Eigen::Vector3d linearSrgbOfReflectance(const Spectrum& reflectance) {
  const D65Observer& o = observer();
  return o.rgb_from_xyz * o.xyzOf([&](std::size_t i) { return reflectance.at(o.nm[i]); });
}

}  // namespace leo::render
