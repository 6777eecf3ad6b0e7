#pragma once
// The `lights:` section's keys (leo/core/option_archive.h). Each light's stated brightness and shape
// go into its render description as stated (render resolves them to radiance, once); where the
// bench's lights sit is the bench's own: the lamp 1.8 m from the work area with a 0.30 m aperture
// (REFERENCE.md), the panels and the co-located light aimed at the work area. A colour (`cct_k` or
// `tint_rgb`) and a brightness given in one of several units are read beside these, as one of.
#include <Eigen/Core>

#include "leo/render/lights/light.h"

namespace leo::sim {

struct SunKeys {
  bool enabled = true;
  render::SunDesc sun;
  Eigen::Vector3d direction_to_sun_world{-0.5, 0.85, 0.2};
  double aperture_radius_m = 0.30;
  double distance_m = 1.8;
  template <class Archive>
  void visit(Archive& a) {
    a("enabled", enabled, "a disabled light is still read and checked");
    a("illuminance_lux", sun.illuminance_lux, "on the plane normal to it");
    a("angular_diameter_deg", sun.angular_diameter_deg, "sampled as a cone");
    a("direction_to_sun_world", direction_to_sun_world, "from the work area towards the lamp");
    a("aperture_radius_m", aperture_radius_m,
      "the lamp's beam leaves a disc this wide (> 0: the room is closed, so a true sun at infinity would light nothing in it)");
    a("distance_m", distance_m, "of the aperture from the work area");
  }
};

struct PanelKeys {
  bool enabled = true;
  Eigen::Vector3d position_world_m{0.6, -0.8, 0.0};
  render::PanelDesc panel;
  template <class Archive>
  void visit(Archive& a) {
    a("enabled", enabled, "a disabled light is still read and checked");
    a("position_world_m", position_world_m, "the panel's centre; it faces the work area");
    a("width_m", panel.width_m, "");
    a("height_m", panel.height_m, "");
  }
};

struct ColocatedKeys {
  bool enabled = true;
  Eigen::Vector3d offset_from_cam_m{0.08, 0.0, 0.0};
  render::SpotDesc spot;
  template <class Archive>
  void visit(Archive& a) {
    a("enabled", enabled, "a disabled light is still read and checked");
    a("offset_from_cam_m", offset_from_cam_m, "where it sits, in the camera frame; it is aimed at the work area");
    a("width_m", spot.width_m, "");
    a("height_m", spot.height_m, "");
    a("beam_angle_deg", spot.beam_angle_deg, "full angle of its beam");
    a("intensity_cd", spot.emission.value, "constant inside the beam (or `flux_lm` instead)");
  }
};

}  // namespace leo::sim
