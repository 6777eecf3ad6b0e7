#include "leo/sim/run/run_figures.h"

#include <string>

#include "leo/core/error.h"

namespace leo::sim {
namespace {

const nlohmann::json& at(const nlohmann::json& j, const char* key, const std::string& path) {
  if (!j.is_object() || !j.contains(key)) throw InputError("run summary: no key '" + path + key + "'");
  return j[key];
}

double number(const nlohmann::json& j, const char* key, const std::string& path) {
  const nlohmann::json& v = at(j, key, path);
  if (!v.is_number()) throw InputError("run summary: key '" + path + key + "' is not a number");
  return v.get<double>();
}

std::optional<double> optionalNumber(const nlohmann::json& j, const char* key, const std::string& path) {
  const nlohmann::json& v = at(j, key, path);
  return v.is_null() ? std::nullopt : std::optional<double>(number(j, key, path));
}

long count(const nlohmann::json& j, const char* key, const std::string& path) { return static_cast<long>(number(j, key, path)); }

}  // namespace

RunFigures runFigures(const nlohmann::json& summary) {
  RunFigures f;
  f.simulated_s = number(summary, "simulated_s", "");
  f.frames = count(at(summary, "render", ""), "frames", "render.");
  const nlohmann::json& events = at(summary, "events", "");
  f.events = static_cast<std::size_t>(count(events, "count", "events."));
  f.event_rate_hz = number(events, "rate_hz", "events.");
  f.noise_fraction = number(events, "noise_fraction", "events.");
  const nlohmann::json& timing = at(summary, "timing", "");
  f.render_s = number(timing, "render_s", "timing.");
  f.sensor_s = number(timing, "sensor_s", "timing.");
  f.detect_s = number(timing, "detect_s", "timing.");
  if (const nlohmann::json& d = at(summary, "detection", ""); !d.is_null()) {
    RunDetectionFigures det;
    det.windows = count(d, "windows", "detection.");
    det.visible_windows = count(d, "visible_windows", "detection.");
    det.false_positives = count(d, "false_positives_visible", "detection.") + count(d, "false_positives_not_visible", "detection.");
    det.rate_visible = optionalNumber(d, "rate_visible", "detection.");
    const nlohmann::json& centre = at(d, "centre_error_px", "detection.");
    det.centre_error_mean_px = optionalNumber(centre, "mean", "detection.centre_error_px.");
    det.centre_error_max_px = optionalNumber(centre, "max", "detection.centre_error_px.");
    f.detection = det;
  }
  if (const nlohmann::json& s = at(summary, "saturation", ""); !s.is_null()) {
    RunSaturationFigures sat;
    sat.frames = count(s, "frames", "saturation.");
    if (const nlohmann::json& roi = at(s, "rgb_roi_percent", "saturation."); !roi.is_null()) {
      sat.roi_mean_percent = number(roi, "mean", "saturation.rgb_roi_percent.");
      sat.roi_max_percent = number(roi, "max", "saturation.rgb_roi_percent.");
    }
    f.saturation = sat;
  }
  return f;
}

}  // namespace leo::sim
