#pragma once
// The short run the bag tests share: 0.2 s of the default scenario at the legacy quality (fast), its
// events in windows of 1000 so that a few are detected, written with its bench bag.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "leosim_process.h"
#include "temp_dir.h"

namespace leo::testing {

struct BagRun {
  std::filesystem::path scenario, out;  // the scenario file, the run folder (out/events.bag)
};

// Writes DIR/short.yaml and runs it into DIR/run; ADD_FAILURE and empty paths when the run fails.
inline BagRun runShortBagScenario(const TempDir& dir) {
  const std::string src = LEOSIM_SOURCE_DIR;
  BagRun r;
  r.scenario = dir.write("short.yaml", "extends: [" + src + "/configs/scenarios/default.yaml, " + src +
                                           "/configs/presets/quality/legacy_4spp.yaml]\n"
                                           "run: {end_s: 0.2, samples_per_pixel: 1, max_depth: 2, event_formats: [bag]}\n"
                                           "detect: {events_per_window: 1000}\n");
  r.out = dir.path() / "run";
  if (runLeosim({"-q", "run", r.scenario.string(), "--out", r.out.string()}, dir.path() / "run.log") != 0) {
    ADD_FAILURE() << readFile(dir.path() / "run.log");
    return {};
  }
  return r;
}

}  // namespace leo::testing
