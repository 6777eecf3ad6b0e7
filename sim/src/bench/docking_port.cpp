#include "leo/sim/bench/docking_port.h"

#include <fmt/format.h>

#include <cmath>

#include "leo/core/error.h"
#include "leo/core/angle.h"

namespace leo::sim {

void DockingPortGeometry::check() const {
  if (!(ring_radius_m > 0.0 && ring_radius_m < 5.0))
    throw OptionError("ring_radius_m", "a number in (0, 5)", fmt::format("{}", ring_radius_m));
  if (!(ring_width_m > 0.0 && ring_width_m < ring_radius_m))
    throw OptionError("ring_width_m", fmt::format("a number in (0, ring_radius_m = {})", ring_radius_m), fmt::format("{}", ring_width_m));
  if (!(marker_length_m > 0.0)) throw OptionError("marker_length_m", "a number > 0", fmt::format("{}", marker_length_m));
  if (!(marker_width_m > 0.0)) throw OptionError("marker_width_m", "a number > 0", fmt::format("{}", marker_width_m));
  if (!(marker_radius_m - 0.5 * marker_width_m > outerRadius()))
    throw OptionError("marker_radius_m",
                      fmt::format("a radius that keeps the markers outside the ring (> {})", outerRadius() + 0.5 * marker_width_m),
                      fmt::format("{}", marker_radius_m));
}

std::array<Eigen::Vector3d, 4> DockingPortGeometry::markerCorners(int i) const {
  const double a = radiansFromDegrees(marker_angles_deg[static_cast<size_t>(i)]);
  const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0), tangent(-std::sin(a), std::cos(a), 0.0);
  const Eigen::Vector3d c = marker_radius_m * radial;
  const double hr = 0.5 * marker_width_m, ht = 0.5 * marker_length_m;
  return {{c - hr * radial - ht * tangent, c + hr * radial - ht * tangent, c + hr * radial + ht * tangent, c - hr * radial + ht * tangent}};
}

}  // namespace leo::sim
