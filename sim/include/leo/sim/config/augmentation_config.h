#pragma once
// The augmentation keys: `mockup.augmentation` in a scene (the panels' materials, which one is worn
// and where), and the choice alone, which dataset sequences make on top of their scenario's panels.
#include <Eigen/Core>
#include <string>

#include "leo/render/materials/material.h"
#include "leo/sim/bench/bench_scene.h"
#include "leo/sim/config/config_reader.h"

namespace leo::sim {

// A panel's material before its file says anything: render's defaults, but white, so that an
// albedo texture is the panel's colour as printed (`albedo_rgb` multiplies it).
render::MaterialDesc augmentationPanelDefaults(const std::string& name);

// `mockup.augmentation.panels.NAME`'s keys over a material (its `albedo_texture` and
// `normal_texture` name files, read beside them). One `roughness` sets both GGX axes.
struct PanelMaterialKeys {
  render::MaterialDesc& material;
  Eigen::Vector3d albedo_rgb;
  double roughness;
  explicit PanelMaterialKeys(render::MaterialDesc& m) : material(m), albedo_rgb(m.albedo.matrix()), roughness(m.roughness_u) {}
  // The keys' values into the material.
  void apply() const {
    material.albedo = albedo_rgb.array();
    material.roughness_u = material.roughness_v = roughness;
  }

  template <class Archive>
  void visit(Archive& a) {
    a.choice("kind", material.kind,
             {{"lambertian", render::MaterialDesc::Kind::kLambertian}, {"conductor", render::MaterialDesc::Kind::kConductor}},
             "how it reflects");
    a("albedo_rgb", albedo_rgb, "multiplies the albedo texture");
    a("metal", material.metal, "conductors: `Al`, `Au`, `Ag`");
    a("roughness", roughness, "conductors: GGX roughness");
    a("albedo_texture_srgb", material.albedo_texture_srgb, "an 8/16-bit albedo texture is sRGB-encoded (a float one is linear)");
    a("normal_scale", material.normal_scale, "scales the normal texture's tangent components");
    a("uv_scale", material.uv_scale, "texture repeats over the mesh's uv");
  }
};

Augmentation readAugmentation(ConfigReader r);

// Reads panel_key (none, or one of a.panels) and placement_key (around_port, replace_mylar) and
// makes that choice on `a`; a panel named where none is described fails saying how to combine files.
void readAugmentationChoice(ConfigReader& r, const std::string& panel_key, const std::string& placement_key, Augmentation& a);

}  // namespace leo::sim
