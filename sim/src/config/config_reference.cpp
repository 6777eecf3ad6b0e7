#include "leo/sim/config/config_reference.h"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "leo/core/error.h"
#include "leo/detect/pipeline.h"
#include "leo/sim/config/augmentation_config.h"
#include "leo/sim/config/option_table.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/config/bench_config.h"
#include "leo/sim/config/lights_config.h"
#include "leo/sim/config/sensor_config.h"
#include "leo/sim/studies/lighting_study.h"

namespace leo::sim {
namespace {

constexpr const char* kOpen = "<!-- keys: ";
constexpr const char* kClose = "<!-- end keys -->";

}  // namespace

namespace {

// Each section with a generated table, in the order configs/README.md shows them, and its table.
struct SectionTable {
  const char* name;
  std::string (*table)();
};
const SectionTable kSectionTables[] = {
    {"camera",
     [] {
       Scenario s;
       return optionTable(CameraKeys{s.camera_lens, s.bench.camera});
     }},
    {"robot",
     [] {
       Scenario s;
       return optionTable(RobotKeys{s.bench.home_q, s.bench.limits, s.look.render_robot, s.look.robot_albedo});
     }},
    {"mockup.port", [] { return optionTable(DockingPortGeometry{}); }},
    {"mockup.look",
     [] {
       MockupLook l;
       return optionTable(LookKeys{l.bus_size_m, l.mylar_roughness_u, l.mylar_roughness_v, l.port_body_albedo});
     }},
    {"mockup.augmentation.panels.NAME",
     [] {
       render::MaterialDesc m = augmentationPanelDefaults("NAME");
       return optionTable(PanelMaterialKeys(m));
     }},
    {"trajectory", [] { return optionTable(TrajectoryTiming{}); }},
    {"trajectory.approach", [] { return optionTable(ApproachOptions{}); }},
    {"trajectory.fly_around", [] { return optionTable(FlyAroundOptions{}); }},
    {"trajectory.tilt_sweep", [] { return optionTable(TiltSweepOptions{}); }},
    {"trajectory.slow_drift", [] { return optionTable(SlowDriftOptions{}); }},
    {"trajectory.random", [] { return optionTable(RandomTrajectoryOptions{}); }},
    {"room",
     [] {
       MockupLook l;
       return optionTable(RoomKeys{l.wall_albedo});
     }},
    {"lights.sun", [] { return optionTable(SunKeys{}); }},
    {"lights.earthshine.panels.NAME", [] { return optionTable(PanelKeys{}); }},
    {"lights.colocated", [] { return optionTable(ColocatedKeys{}); }},
    {"sensor",
     [] {
       Scenario s;
       return optionTable(SensorKeys{s.optics, s.dvs, s.aps_enabled, s.aps});
     }},
    {"run", [] { return optionTable(RunOptions{}); }},
    {"detect", [] { return optionTable(detect::DetectionOptions{}); }},
    {"study", [] { return optionTable(LightingStudyGrid{}); }},
};

}  // namespace

std::vector<std::string> configReferenceSections() {
  std::vector<std::string> names;
  for (const SectionTable& t : kSectionTables) names.emplace_back(t.name);
  return names;
}

std::string configReferenceTable(const std::string& section) {
  for (const SectionTable& t : kSectionTables)
    if (section == t.name) return t.table();
  throw std::invalid_argument("no generated key table for section '" + section + "'");
}

std::string withConfigReferenceTables(const std::string& text, const std::string& file_name) {
  std::istringstream in(text);
  std::string out, line;
  int line_no = 0, open_line = 0;
  bool inside = false;
  while (std::getline(in, line)) {
    ++line_no;
    const bool opens = line.rfind(kOpen, 0) == 0, closes = line == kClose;
    if (inside && !closes) {
      if (opens)
        throw InputError(fmt::format("{}:{}: a key table opened at line {} is not closed before this one", file_name, line_no, open_line));
      continue;  // the old table, replaced
    }
    if (closes && !inside)
      throw InputError(fmt::format("{}:{}: '{}' without a '{}SECTION -->' before it", file_name, line_no, kClose, kOpen));
    out += line + "\n";
    if (closes) {
      inside = false;
      continue;
    }
    if (!opens) continue;
    const std::string rest = line.substr(std::string(kOpen).size());
    const auto end = rest.find(" -->");
    const std::string section = end == std::string::npos ? "" : rest.substr(0, end);
    const auto known = configReferenceSections();
    if (std::find(known.begin(), known.end(), section) == known.end())
      throw InputError(fmt::format("{}:{}: no generated key table for section '{}' (expected one of: {})", file_name, line_no, section,
                                   fmt::join(known, ", ")));
    out += configReferenceTable(section);
    inside = true, open_line = line_no;
  }
  if (inside) throw InputError(fmt::format("{}:{}: a key table opened here is not closed ('{}')", file_name, open_line, kClose));
  return out;
}

}  // namespace leo::sim
