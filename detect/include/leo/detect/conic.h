#pragma once
// Conics and ellipses in pixel coordinates. A conic is the symmetric 3×3 matrix C with
// x^T C x = 0 for x = (u, v, 1), i.e. A u² + B uv + C v² + D u + E v + F = 0 with
// C = [[A, B/2, D/2], [B/2, C, E/2], [D/2, E/2, F]].
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace leo::detect {

struct Ellipse {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  double semi_major_px = 0.0;  // a >= b
  double semi_minor_px = 0.0;
  double angle_rad = 0.0;  // of the major axis, from +u towards +v (image y points down), in [0, π)

  Eigen::Vector2d pointAt(double phase_rad) const;
  std::vector<Eigen::Vector2d> sample(int count) const;
  double area() const;
  // The same ellipse in the convention above (a >= b, angle in [0, π)), from any axes and angle.
  Ellipse canonical() const;
};

using Conic = Eigen::Matrix3d;

Conic conicFromCoefficients(double A, double B, double C, double D, double E, double F);
Conic conicFromEllipse(const Ellipse& e);
// The ellipse a conic describes; nullopt for hyperbolas, parabolas, imaginary or degenerate conics.
std::optional<Ellipse> ellipseFromConic(const Conic& c);
// First-order (Sampson) distance of a point to the conic, in pixels.
double sampsonDistance(const Conic& c, const Eigen::Vector2d& p);
// Distance to the nearest point of the ellipse (Newton on the parametric form; exact to ~1e-9 px).
double geometricDistance(const Ellipse& e, const Eigen::Vector2d& p);
// The same, positive outside the ellipse and negative inside.
double signedGeometricDistance(const Ellipse& e, const Eigen::Vector2d& p);

}  // namespace leo::detect
