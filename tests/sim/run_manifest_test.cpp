// manifest.json's `options` lists every option a run used, defaults included: each key of every
// generated table in configs/README.md (the same visit() that fills it) is in the manifest with
// the value the scenario holds.
#include "leo/sim/run/run_manifest.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>

#include "leo/sim/config/config_reference.h"
#include "leo/sim/config/option_json.h"
#include "leo/sim/config/scenario.h"
#include "temp_dir.h"

namespace leo::sim {
namespace {
namespace fs = std::filesystem;

// The keys of a generated table, dotted as the table writes them.
std::vector<std::string> tableKeys(const std::string& section) {
  std::vector<std::string> keys;
  std::istringstream in(configReferenceTable(section));
  const std::regex row(R"(^\| `([^`]+)` \|)");
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, m, row)) keys.push_back(m[1]);
  return keys;
}

// j at a dotted path (a NAME part: the first entry of that map); nullptr when a part is missing.
const nlohmann::json* at(const nlohmann::json& j, const std::string& dotted) {
  const nlohmann::json* node = &j;
  std::istringstream parts(dotted);
  for (std::string part; std::getline(parts, part, '.');) {
    if (!node->is_object()) return nullptr;
    if (part == "NAME") {
      if (node->empty()) return nullptr;
      node = &node->begin().value();
      continue;
    }
    const auto it = node->find(part);
    if (it == node->end()) return nullptr;
    node = &*it;
  }
  return node;
}

TEST(RunManifest, OptionsListEveryDocumentedKeyOfTheScenario) {
  // The default scenario with a panel worn and the approach generator.
  leo::testing::TempDir dir;
  const fs::path file =
      dir.write("s.yaml", "extends: [" + (fs::path(LEOSIM_SOURCE_DIR) / "configs/scenarios/default.yaml").string() + ", " +
                              (fs::path(LEOSIM_SOURCE_DIR) / "configs/presets/augmentation/gold_foil.yaml").string() + "]\n");
  const Scenario s = loadScenario(file);
  const nlohmann::json options = scenarioOptionsJson(s);
  std::string missing;
  for (const std::string& section : configReferenceSections()) {
    if (section == "run" || section == "study") continue;  // the run's own (options.run), and a study's
    if (section.rfind("trajectory.", 0) == 0 && section != "trajectory." + s.trajectory_kind) continue;  // the generator used
    for (const std::string& key : tableKeys(section)) {
      // principal_point_px is absent (the image centre) unless given, as in the config.
      if (key == "principal_point_px") continue;
      if (!at(options, section + "." + key)) missing += section + "." + key + "\n";
    }
  }
  EXPECT_EQ(missing, "");
  // Values, not the file's text: the ones resolved from a preset and defaults.
  EXPECT_EQ(options["camera"]["focal_length_mm"], 4.5);
  EXPECT_EQ(options["mockup"]["augmentation"]["panel"], "gold_foil");
  EXPECT_EQ(options["mockup"]["augmentation"]["panels"]["gold_foil"]["metal"], "Au");
  EXPECT_EQ(options["trajectory"]["approach"]["to_range_m"], 0.45);
  EXPECT_EQ(options["seed"], s.seed);
  EXPECT_DOUBLE_EQ(options["camera"]["world_from_cam"]["translation_m"][2].get<double>(), s.bench.world_from_cam.translation().z());
}

TEST(RunManifest, ARunsOptionsAreEveryRunKey) {
  const nlohmann::json run = optionsJson(RunOptions{});
  for (const std::string& key : tableKeys("run")) EXPECT_TRUE(at(run, key)) << key;
}

}  // namespace
}  // namespace leo::sim
