#pragma once
// `leosim study convergence`: one short window of a scenario rendered at several render qualities
// and at a reference quality, each sensed by the scenario's own DVS (same seed, same noise), and
// compared with the reference by its events and by the noise in what the sensor sees. Users pick
// their quality from the table; the tests use it to hold the default quality to its promise.
//
// Frames are rendered at a fixed rate, or (own_time_sampling) each quality when its own time
// sampling says, as `leosim run` would (the reference stays on the fixed grid), and cached per
// quality in OUT/frames/NAME/, keyed by the scenario, the quality and the time, so a killed study
// starts again where it stopped and a new quality beside old ones renders only itself.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "leo/sim/run/run_options.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/studies/convergence_metrics.h"

namespace leo::sim {

struct RenderQuality {
  std::string name;
  RunOptions run;  // only its quality fields count: samples, sampler, adaptive sampling, depth
  std::string describe() const;
};

// What a qualities file's `reference:` is called unless it says `name:`.
inline constexpr const char* kQualitiesFileReferenceName = "reference";

struct ConvergenceStudyOptions {
  double start_s = 0.5, end_s = 0.7;
  double rate_hz = 400.0;
  std::vector<RenderQuality> qualities;
  RenderQuality reference;
  int threads = 0;
  // Cached frames are normally reused only by the build that made them (a changed renderer makes
  // other frames); a user who knows the reference's renderer did not change can keep it.
  bool reuse_frames_from_other_builds = false;
  // Each quality renders at the times its run options' time sampling picks (fixed at its
  // render_rate_hz, or adaptive as leosim run paces it, without the APS exposures and checkpoints a
  // run adds), so that what a run's frame rate does to the events is measured too.
  bool own_time_sampling = false;
  void checkWindow() const;  // the window and rate alone, so a CLI can check them before loading a scenario
  void check() const;
};

// The image split by what the pixels see over the window (at its first or last frame): the port
// (its body, the ring and the markers), the rest of the mock-up (the foil), and the room (walls,
// table, robot), where the events come from the light the moving mock-up throws around.
enum class ImageRegion { kRoom = 0, kMockup = 1, kPort = 2 };
constexpr int kImageRegions = 3;

struct RegionAgreement {
  std::size_t events = 0;
  double count_correlation = 1.0;
};

struct ConvergenceRow {
  std::string name, quality;
  std::array<RegionAgreement, kImageRegions> regions;
  bool is_reference = false;
  EventCountStats events;
  double count_correlation = 1.0, count_correlation_4x4 = 1.0;  // against the reference
  // Over 4 × 4 px tiles and 10 ms bins: whether the events also come when the reference's do
  // (a lower frame rate spreads them evenly between frames).
  double count_correlation_4x4_10ms = 1.0;
  LogInputError log_error;         // likewise; zero for the reference
  bool log_error_measured = true;  // false: the quality rendered at other times than the reference
  double threshold = 0.0;          // the DVS's mean ON/OFF threshold
  double mean_spp = 0.0;
  std::size_t frames = 0;
  double render_s = 0.0, sensor_s = 0.0;  // wall time over the window's frames (cached frames keep theirs)
  double simulated_s = 0.0;
  double wallPerSimulated() const { return simulated_s > 0.0 ? (render_s + sensor_s) / simulated_s : 0.0; }
};

// Writes OUT/convergence.csv, OUT/convergence.md and OUT/plots/convergence.png; returns the rows,
// the reference first.
std::vector<ConvergenceRow> runConvergenceStudy(const Scenario& scenario, const ConvergenceStudyOptions& options,
                                                const std::filesystem::path& out);

// The scenario's own quality, plain fixed counts, and the reference: the study's defaults.
ConvergenceStudyOptions defaultConvergenceStudy(const Scenario& scenario, const std::vector<int>& fixed_spp, int reference_spp);

}  // namespace leo::sim

namespace leo::sim {

// Qualities from a YAML file: `qualities: {NAME: {run keys}, ...}` (each over the scenario's own
// run options, e.g. {samples_per_pixel: 16} or {sampler: sobol, adaptive_sampling: {...}}) and an
// optional `reference: {run keys}`. Throws ConfigError at the bad key's file:line:column.
void readQualitiesFile(const std::filesystem::path& file, const Scenario& scenario, ConvergenceStudyOptions& options);

}  // namespace leo::sim
