#pragma once
// `leosim study lighting`: one scenario over a grid of lighting settings (sun azimuth × elevation,
// Earthshine level, co-located light on or off), each a resumable run in DIR/settings/NAME/, tabulated
// in DIR/study.csv (APS RoI saturation, event rate, detection rate, centre error) and plotted in
// DIR/plots/: "studying lighting geometry offline".
//   study:
//     scenario: ../scenarios/default.yaml
//     run: {start_s: 0, end_s: 0.6, samples_per_pixel: 2}     # overrides the scenario's run
//     sun_azimuth_deg: [60, 90, 120, 150]   # of the direction to the sun, about world +z from +x
//     sun_elevation_deg: [15, 35]           # above the world xy plane
//     earthshine_scale: [1.0]               # multiplies every Earthshine panel's luminance
//     colocated: [true]
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "leo/sim/config/scenario.h"
#include "leo/sim/jobs/shard.h"

namespace leo::sim {

struct LightingSetting {
  std::string name;                                          // from the values, so changed values never reuse an old run
  std::optional<double> sun_azimuth_deg, sun_elevation_deg;  // absent: the scenario's sun
  double earthshine_scale = 1.0;
  bool colocated = true;
};

// The grid's axes, `study:`'s keys beside `scenario` and `run`; the settings are their product.
struct LightingStudyGrid {
  std::vector<double> sun_azimuth_deg, sun_elevation_deg;
  std::vector<double> earthshine_scale{1.0};
  std::vector<bool> colocated{true};
  void check() const;

  template <class Archive>
  void visit(Archive& a) {
    a("sun_azimuth_deg", sun_azimuth_deg, "of the direction to the sun, about world +z from +x; empty: the scenario's sun");
    a("sun_elevation_deg", sun_elevation_deg, "above the world xy plane, in (-90, 90); given with the azimuths");
    a("earthshine_scale", earthshine_scale, "multiplies every Earthshine panel's stated brightness");
    a("colocated", colocated, "the light beside the camera on or off");
  }
};

struct LightingStudy {
  std::filesystem::path source_file;
  std::shared_ptr<const Scenario> scenario;
  RunOptions run;
  LightingStudyGrid grid;
  std::vector<LightingSetting> settings;
};

LightingStudy loadLightingStudy(const std::filesystem::path& file);  // throws ConfigError
// The scenario with one setting applied (its variant names the setting).
Scenario applyLightingSetting(const Scenario& base, const LightingSetting& setting);
// Every Earthshine panel's luminance times `scale`; panels left dark are removed (so a scale of 0
// costs no light samples).
void scaleEarthshine(BenchLighting& lighting, double scale);
// The direction to the sun in the world frame: azimuth about world +z from +x, elevation above xy.
Eigen::Vector3d sunDirectionWorld(double azimuth_deg, double elevation_deg);

struct LightingStudyRow {
  LightingSetting setting;
  std::optional<double> roi_saturation_mean_percent, roi_saturation_max_percent, detection_rate, centre_error_mean_px;
  double event_rate_hz = 0.0;
  long windows = 0;
};

struct LightingStudyResult {
  std::vector<LightingStudyRow> rows;  // every setting's, in the study's order, once all have finished
  std::vector<std::string> missing;    // settings no shard has finished yet (then study.csv is not written)
  int settings_run = 0;                // by this call
};

// Runs the settings `shard` owns (each a resumable run; a finished one is not redone), then writes
// study.csv and the plot from every setting's finished run once none is missing: shards into one
// folder give byte for byte what one process gives, and whichever finishes last writes the table.
LightingStudyResult runLightingStudy(const LightingStudy& study, const std::filesystem::path& out_dir, int threads,
                                     const Shard& shard = {});

}  // namespace leo::sim
