#include "leo/sim/run/expectations.h"

#include <fmt/format.h>

#include <sstream>

#include "leo/sim/config/config_reader.h"

namespace leo::sim {

std::vector<Expectation> loadExpectations(const std::filesystem::path& path) {
  const ConfigNodePtr root_node = loadConfigFile(path);
  ConfigReader root(*root_node, "");
  if (!root.has("expect")) throw ConfigError(root.where(), "expected a map 'expect:' of summary keys with {min, max} bounds");
  std::vector<Expectation> out;
  auto bounds = root.namedSections("expect");
  for (auto& [key, bound] : bounds) {
    Expectation e{key, std::nullopt, std::nullopt, bound.where()};
    if (bound.has("min")) e.min = bound.requiredNumber("min");
    if (bound.has("max")) e.max = bound.requiredNumber("max");
    out.push_back(e);
  }
  rejectUnusedKeys(*root_node);  // a misspelt bound is named as such before "no bound" is
  for (size_t i = 0; i < out.size(); ++i) {
    const Expectation& e = out[i];
    if (!e.min && !e.max) bounds[i].second.fail("min", "a bound: min, max or both");
    if (e.min && e.max && *e.min > *e.max) bounds[i].second.fail("max", fmt::format("a number >= min = {}", *e.min));
  }
  return out;
}

std::string ExpectationResult::describe() const {
  std::string bounds;
  if (expectation.min) bounds += fmt::format("min {}", *expectation.min);
  if (expectation.max) bounds += fmt::format("{}max {}", bounds.empty() ? "" : ", ", *expectation.max);
  return fmt::format("{} {} = {} ({})", passed ? "PASS" : "FAIL", expectation.key,
                     value ? fmt::format("{:.6g}", *value) : std::string("missing"), bounds);
}

std::vector<ExpectationResult> checkExpectations(const nlohmann::json& summary, const std::vector<Expectation>& expectations) {
  std::vector<ExpectationResult> results;
  for (const auto& e : expectations) {
    const nlohmann::json* node = &summary;
    std::stringstream parts(e.key);
    for (std::string part; node && std::getline(parts, part, '.');)
      node = node->is_object() && node->contains(part) ? &(*node)[part] : nullptr;
    ExpectationResult r{e, std::nullopt, false};
    if (node && node->is_number())
      r.value = node->get<double>();
    else if (node && node->is_boolean())
      r.value = node->get<bool>() ? 1.0 : 0.0;
    r.passed = r.value && (!e.min || *r.value >= *e.min) && (!e.max || *r.value <= *e.max);
    results.push_back(r);
  }
  return results;
}

}  // namespace leo::sim
