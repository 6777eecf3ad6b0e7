#pragma once
// Regression thresholds on a run's summary.json, for users who put leosim in their own CI:
//   expect:
//     detection.centre_error_px.mean: {max: 2.0}
//     detection.rate_visible: {min: 0.95}
//     saturation.rgb_roi_percent.max: {max: 60}
// A key that is missing or null in the summary fails (a detector that stopped reporting has regressed).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "leo/sim/config/config_node.h"

namespace leo::sim {

struct Expectation {
  std::string key;  // dotted path into summary.json
  std::optional<double> min, max;
  SourceLocation where;
};

// Throws ConfigError (file:line) for malformed files, unknown fields and bounds that cannot hold.
std::vector<Expectation> loadExpectations(const std::filesystem::path& path);

struct ExpectationResult {
  Expectation expectation;
  std::optional<double> value;
  bool passed = false;
  std::string describe() const;  // "PASS detection.rate_visible = 1 (min 0.95)"
};

std::vector<ExpectationResult> checkExpectations(const nlohmann::json& summary, const std::vector<Expectation>& expectations);

// Exit status for a failed expectation (0 ok, 1 internal error, 2 bad input).
constexpr int kExpectationFailedExit = 3;

}  // namespace leo::sim
