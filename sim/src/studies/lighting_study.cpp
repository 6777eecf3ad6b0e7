#include "leo/sim/studies/lighting_study.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <fstream>

#include "leo/core/atomic_file.h"
#include "leo/core/error.h"
#include "leo/sim/config/config_reader.h"
#include "leo/sim/config/option_reader.h"
#include "leo/sim/config/run_options_config.h"
#include "leo/sim/run/run.h"
#include "leo/sim/run/run_figures.h"
#include "leo/sim/io/time_series_plot.h"
#include "leo/core/angle.h"

namespace leo::sim {
namespace fs = std::filesystem;
namespace {

std::string settingName(const LightingSetting& s) {
  std::string name = s.sun_azimuth_deg ? fmt::format("sun_az{:g}_el{:g}", *s.sun_azimuth_deg, *s.sun_elevation_deg) : "sun_as_scenario";
  name += fmt::format("_earthshine{:g}_colocated{}", s.earthshine_scale, s.colocated ? "on" : "off");
  return name;
}

std::string cell(const std::optional<double>& v) { return v ? fmt::format("{:.6g}", *v) : std::string(); }

}  // namespace

void LightingStudyGrid::check() const {
  if (sun_azimuth_deg.empty() != sun_elevation_deg.empty())
    throw OptionError(sun_azimuth_deg.empty() ? "sun_azimuth_deg" : "sun_elevation_deg",
                      "a list of angles (azimuth and elevation come together)", "only one of them");
  for (double e : sun_elevation_deg)
    if (!(e > -90.0 && e < 90.0)) throw OptionError("sun_elevation_deg", "angles in (-90, 90)", fmt::format("{}", e));
  for (double k : earthshine_scale)
    if (!(k >= 0.0)) throw OptionError("earthshine_scale", "numbers >= 0", fmt::format("{}", k));
}

LightingStudy loadLightingStudy(const fs::path& file) {
  LightingStudy study;
  study.source_file = file;
  const ConfigNodePtr root_node = loadConfigFile(file);
  ConfigReader root(*root_node, "");
  ConfigReader st = root.section("study");
  study.scenario = std::make_shared<const Scenario>(loadScenario(st.requiredPath("scenario")));
  study.run = study.scenario->run;
  ConfigReader run = st.section("run");
  readRunOptions(run, study.run);
  readOptions(st, study.grid);
  const LightingStudyGrid& g = study.grid;
  if (!g.sun_azimuth_deg.empty() && !study.scenario->lighting.sun)
    st.fail("sun_azimuth_deg", "a scenario whose sun is enabled (this one's is off)");
  const std::vector<double>& az = g.sun_azimuth_deg;
  const std::vector<double>& el = g.sun_elevation_deg;
  for (size_t i = 0; i < std::max<size_t>(1, az.size()); ++i)
    for (size_t j = 0; j < std::max<size_t>(1, el.size()); ++j)
      for (double k : g.earthshine_scale)
        for (bool c : g.colocated) {
          LightingSetting s;
          if (!az.empty()) s.sun_azimuth_deg = az[i], s.sun_elevation_deg = el[j];
          s.earthshine_scale = k;
          s.colocated = c;
          s.name = settingName(s);
          study.settings.push_back(s);
        }
  rejectUnusedKeys(*root_node);
  return study;
}

void scaleEarthshine(BenchLighting& lighting, double scale) {
  for (auto& p : lighting.earthshine) p.panel.emission.scale *= scale;
  lighting.earthshine.erase(std::remove_if(lighting.earthshine.begin(), lighting.earthshine.end(),
                                           [](const NamedPanel& p) { return !(p.panel.luminanceCdM2() > 0.0); }),
                            lighting.earthshine.end());
}

Eigen::Vector3d sunDirectionWorld(double azimuth_deg, double elevation_deg) {
  const double az = radiansFromDegrees(azimuth_deg), el = radiansFromDegrees(elevation_deg);
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

Scenario applyLightingSetting(const Scenario& base, const LightingSetting& setting) {
  Scenario s = base;
  if (setting.sun_azimuth_deg && s.lighting.sun)
    s.lighting.sun->direction_to_sun_world = sunDirectionWorld(*setting.sun_azimuth_deg, *setting.sun_elevation_deg);
  scaleEarthshine(s.lighting, setting.earthshine_scale);
  if (!setting.colocated) s.lighting.colocated.reset();
  s.variant = "lighting study: " + setting.name;
  return s;
}

LightingStudyResult runLightingStudy(const LightingStudy& study, const fs::path& out, int threads, const Shard& shard) {
  shard.check();
  LightingStudyResult result;
  RunOptions o = study.run;
  o.threads = threads;
  o.replace_other_run = true;  // its own folder: a run of an older build or other settings is remade
  o.write_animation = false;
  // Every setting's summary: from its run where this shard owns it, else from the run another
  // shard finished in the same folder.
  std::vector<std::optional<nlohmann::json>> summaries(study.settings.size());
  for (size_t k = 0; k < study.settings.size(); ++k) {
    const LightingSetting& setting = study.settings[k];
    const Scenario s = applyLightingSetting(*study.scenario, setting);
    const fs::path dir = out / "settings" / setting.name;
    if (shard.owns(k)) {
      spdlog::info("lighting study: setting {} of {}: {}", k + 1, study.settings.size(), setting.name);
      summaries[k] = runScenario(s, o, dir).json;
      ++result.settings_run;
    } else {
      summaries[k] = finishedRunSummary(dir, runIdentity(s, o));
      if (!summaries[k]) result.missing.push_back(setting.name);
    }
  }
  if (!result.missing.empty()) return result;
  std::vector<LightingStudyRow>& rows = result.rows;
  for (size_t k = 0; k < study.settings.size(); ++k) {
    const RunFigures f = runFigures(*summaries[k]);
    LightingStudyRow row{study.settings[k], std::nullopt, std::nullopt, std::nullopt, std::nullopt, f.event_rate_hz, 0};
    if (f.saturation)
      row.roi_saturation_mean_percent = f.saturation->roi_mean_percent, row.roi_saturation_max_percent = f.saturation->roi_max_percent;
    if (f.detection) {
      row.detection_rate = f.detection->rate_visible;
      row.centre_error_mean_px = f.detection->centre_error_mean_px;
      row.windows = f.detection->windows;
    }
    rows.push_back(row);
  }
  writeFileAtomically(out / "study.csv", [&](std::ostream& csv) {
    csv << "setting,sun_azimuth_deg,sun_elevation_deg,earthshine_scale,colocated,aps_roi_saturation_mean_percent,aps_roi_saturation_max_percent,"
           "event_rate_hz,detection_windows,detection_rate_visible,centre_error_mean_px\n";
    for (const auto& r : rows)
      csv << fmt::format("{},{},{},{:g},{},{},{},{:.6g},{},{},{}\n", r.setting.name, cell(r.setting.sun_azimuth_deg),
                         cell(r.setting.sun_elevation_deg), r.setting.earthshine_scale, r.setting.colocated ? 1 : 0,
                         cell(r.roi_saturation_mean_percent), cell(r.roi_saturation_max_percent), r.event_rate_hz, r.windows,
                         cell(r.detection_rate), cell(r.centre_error_mean_px));
  });
  // Against the sun's azimuth, one curve per (elevation, Earthshine, co-located) combination.
  if (!rows.empty() && rows.front().setting.sun_azimuth_deg) {
    PlotPanel sat{"APS mock-up (RoI) saturation, mean over the run", "saturated (%)", {}, 0.0, 100.0, "sun azimuth (deg)"};
    PlotPanel err{"detection centre error, mean", "error (px)", {}, 0.0, -1.0, "sun azimuth (deg)"};
    std::map<std::string, size_t> curve;
    const cv::Scalar colours[] = {{200, 80, 0}, {0, 140, 255}, {40, 160, 40}, {160, 40, 160}, {0, 0, 200}, {120, 120, 120}};
    for (const auto& r : rows) {
      const std::string name = fmt::format("el {:g}, es {:g}, co {}", *r.setting.sun_elevation_deg, r.setting.earthshine_scale,
                                           r.setting.colocated ? "on" : "off");
      auto [it, added] = curve.emplace(name, curve.size());
      if (added) {
        const cv::Scalar c = colours[it->second % 6];
        sat.series.push_back({name, c, PlotSeries::Style::kLine, {}});
        err.series.push_back({name, c, PlotSeries::Style::kLine, {}});
      }
      if (r.roi_saturation_mean_percent)
        sat.series[it->second].points.emplace_back(*r.setting.sun_azimuth_deg, *r.roi_saturation_mean_percent);
      if (r.centre_error_mean_px) err.series[it->second].points.emplace_back(*r.setting.sun_azimuth_deg, *r.centre_error_mean_px);
    }
    writeTimeSeriesPlot(out / "plots" / "lighting_study.png", {sat, err});
  }
  return result;
}

}  // namespace leo::sim
