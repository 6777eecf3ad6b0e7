#pragma once
// The docking port's reflective features (scaled Lockheed Martin MAP). These numbers are the single
// source for both the mesh generator and the ground truth: neither keeps its own copy.
// Ring frame: origin at the ring centre, z along the port's outward normal, x towards marker 0's
// reference direction; the ring lies in z = 0.
#include <Eigen/Core>
#include <array>
#include <vector>

namespace leo::sim {

struct DockingPortGeometry {
  // false: the mock-up without a port (no body, ring or markers; the ground truth says "not
  // visible" and labels are empty), for negatives in training data and false-positive rates.
  bool present = true;
  double ring_radius_m = 0.10;  // centre line (REFERENCE.md defaults; MAP dimensions are not public)
  double ring_width_m = 0.012;
  double marker_length_m = 0.030;                                 // along the tangent
  double marker_width_m = 0.015;                                  // along the radius
  double marker_radius_m = 0.14;                                  // marker centres
  std::array<double, 3> marker_angles_deg{{90.0, 210.0, 330.0}};  // 120° apart

  void check() const;
  template <class Archive>
  void visit(Archive& a) {
    a("present", present, "false: a mock-up without the port (negatives; `configs/scenarios/no_port.yaml`)");
    a("ring_radius_m", ring_radius_m, "centre-line radius of the navigational ring");
    a("ring_width_m", ring_width_m, "the ring's radial width");
    a("marker_length_m", marker_length_m, "the three rectangular markers' length, along the tangent");
    a("marker_width_m", marker_width_m, "their width, along the radius");
    a("marker_radius_m", marker_radius_m, "radius of the marker centres");
    a("marker_angles_deg", marker_angles_deg, "in the ring frame, from ring x towards ring y");
  }
  double innerRadius() const { return ring_radius_m - 0.5 * ring_width_m; }
  double outerRadius() const { return ring_radius_m + 0.5 * ring_width_m; }
  // Corners of marker i in the ring frame (z = 0), counter-clockwise seen from +z.
  std::array<Eigen::Vector3d, 4> markerCorners(int i) const;
};

}  // namespace leo::sim
