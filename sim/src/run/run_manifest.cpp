#include "leo/sim/run/run_manifest.h"

#include <cstdlib>
#include <ctime>

#include "leo/core/atomic_file.h"
#include "leo/core/build_info.h"
#include "leo/sim/config/option_json.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/config/sensor_config.h"

namespace leo::sim {

nlohmann::json configToJson(const ConfigNode& node) {
  switch (node.kind) {
    case ConfigNode::Kind::kNull: return nullptr;
    case ConfigNode::Kind::kScalar: {
      if (node.scalar == "true") return true;
      if (node.scalar == "false") return false;
      char* end = nullptr;
      const double d = std::strtod(node.scalar.c_str(), &end);
      if (!node.scalar.empty() && *end == '\0') return d;
      return node.scalar;
    }
    case ConfigNode::Kind::kSequence: {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& item : node.items) a.push_back(configToJson(*item));
      return a;
    }
    case ConfigNode::Kind::kMap: {
      nlohmann::json o = nlohmann::json::object();
      for (const auto& e : node.entries) o[e.key] = configToJson(*e.value);
      return o;
    }
  }
  return nullptr;
}

std::string isoTimestampUtc(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

RunManifest::RunManifest(std::string command, const std::filesystem::path& config_file, const ConfigNode* resolved,
                         std::uint64_t seed) {
  const BuildInfo& b = buildInfo();
  doc_["command"] = std::move(command);
  doc_["config_file"] = config_file.string();
  doc_["config"] = resolved ? configToJson(*resolved) : nlohmann::json(nullptr);
  doc_["seed"] = seed;
  doc_["leosim"] = {{"version", b.version}, {"git_hash", b.git_hash}, {"build_type", b.build_type}};
  nlohmann::json deps = nlohmann::json::object();
  for (const auto& [name, version] : b.dependencies) deps[name] = version;
  doc_["dependencies"] = deps;
  doc_["started_utc"] = isoTimestampUtc(std::chrono::system_clock::now());
  doc_["finished_utc"] = nullptr;
}

void RunManifest::write(const std::filesystem::path& run_dir, bool finished) {
  if (finished) doc_["finished_utc"] = isoTimestampUtc(std::chrono::system_clock::now());
  writeFileAtomically(run_dir / "manifest.json", doc_.dump(2) + "\n");
}

nlohmann::json scenarioOptionsJson(const Scenario& s) {
  // The archives visit non-const fields (reading writes through them): the sensor's are copied.
  eventcam::OpticsOptions optics = s.optics;
  eventcam::DvsOptions dvs = s.dvs;
  bool aps_enabled = s.aps_enabled;
  eventcam::ApsOptions aps = s.aps;
  return {{"sensor", optionsJson(SensorKeys{optics, dvs, aps_enabled, aps})}, {"detect", optionsJson(s.detection)}};
}

}  // namespace leo::sim
