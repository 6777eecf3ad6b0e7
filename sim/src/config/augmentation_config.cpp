#include "leo/sim/config/augmentation_config.h"

#include <filesystem>
#include <vector>

#include "leo/sim/config/option_reader.h"

namespace leo::sim {

render::MaterialDesc augmentationPanelDefaults(const std::string& name) {
  render::MaterialDesc m;
  m.name = name;
  m.albedo = render::Rgb::Ones();
  return m;
}

namespace {

// A panel's material: Lambertian or conductor, with the textures it wears.
render::MaterialDesc readPanelMaterial(ConfigReader r, const std::string& name) {
  render::MaterialDesc m = augmentationPanelDefaults(name);
  PanelMaterialKeys keys(m);
  OptionReadArchive archive(r);
  keys.visit(archive);
  keys.apply();
  auto texture = [&](const std::string& key) -> std::string {
    if (!r.has(key)) return "";
    const std::filesystem::path p = r.requiredPath(key);
    if (!std::filesystem::is_regular_file(p))
      r.fail(key, "an image file (" + p.string() + " does not exist; `leosim assets` makes the shipped ones)");
    return p.string();
  };
  m.albedo_texture = texture("albedo_texture");
  m.normal_texture = texture("normal_texture");
  r.check(m);
  return m;
}

}  // namespace

void readAugmentationChoice(ConfigReader& r, const std::string& panel_key, const std::string& placement_key, Augmentation& a) {
  std::vector<std::string> names{Augmentation::kNoPanel};
  for (const auto& [name, material] : a.panels) names.push_back(name);
  if (a.panels.empty() && r.string(panel_key, Augmentation::kNoPanel) != Augmentation::kNoPanel)
    r.fail(panel_key,
           "a panel described under mockup.augmentation.panels, and none is (an augmentation preset goes on top of a scenario: "
           "extends: [scenario.yaml, preset.yaml])");
  const std::string panel = r.choice(panel_key, Augmentation::kNoPanel, names);
  const std::string placement = r.choice(placement_key, Augmentation::kDefaultPlacement, {"around_port", "replace_mylar"});
  a.choose(panel, placement == "replace_mylar" ? Augmentation::Placement::kReplaceMylar : Augmentation::Placement::kAroundPort);
}

Augmentation readAugmentation(ConfigReader r) {
  Augmentation a;
  // Every listed panel is read (and its files checked) whether or not it is chosen.
  for (auto& [name, panel] : r.namedSections("panels")) a.panels.emplace_back(name, readPanelMaterial(panel, name));
  readAugmentationChoice(r, "panel", "placement", a);
  a.patch_size_m = r.number("patch_size_m", a.patch_size_m);
  a.patch_radius_m = r.number("patch_radius_m", a.patch_radius_m);
  if (!(a.patch_size_m > 0.0 && a.patch_size_m <= 0.3)) r.fail("patch_size_m", "a size in (0, 0.3] m");
  if (!(a.patch_radius_m >= 0.0 && a.patch_radius_m <= 1.0)) r.fail("patch_radius_m", "a distance in [0, 1] m");
  return a;
}

}  // namespace leo::sim
