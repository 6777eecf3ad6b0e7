// YAML → detect::DetectionOptions. The keys, defaults and units are documented in configs/README.md.
#include "leo/sim/config/detection_config.h"

#include "leo/core/error.h"

namespace leo::sim {
namespace {

// Checked by the caller, after the window's and the skeleton's keys (the order errors are reported in).
void readRansac(ConfigReader& ransac, detect::RansacEllipseOptions& o) {
  o.max_iterations = ransac.integer("max_iterations", o.max_iterations);
  o.inlier_threshold_px = ransac.number("inlier_threshold_px", o.inlier_threshold_px);
  o.min_inliers = ransac.integer("min_inliers", o.min_inliers);
  o.min_axis_ratio = ransac.number("min_axis_ratio", o.min_axis_ratio);
  o.min_semi_minor_px = ransac.number("min_semi_minor_px", o.min_semi_minor_px);
  o.max_semi_major_px = ransac.number("max_semi_major_px", o.max_semi_major_px);
  o.coverage_sectors = ransac.integer("coverage_sectors", o.coverage_sectors);
}

void readRefine(ConfigReader refine, detect::EllipseRefineOptions& o) {
  o.enabled = refine.boolean("enabled", o.enabled);
  o.perimeter_samples = refine.integer("perimeter_samples", o.perimeter_samples);
  o.blur_sigma_px = refine.number("blur_sigma_px", o.blur_sigma_px);
  o.max_axis_change = refine.number("max_axis_change", o.max_axis_change);
  o.max_centre_shift_px = refine.number("max_centre_shift_px", o.max_centre_shift_px);
  o.initial_step_px = refine.number("initial_step_px", o.initial_step_px);
  o.min_support = refine.number("min_support", o.min_support);
  refine.check(o);
}

void readTracker(ConfigReader tracker, detect::PoseTrackerOptions& o) {
  o.enabled = tracker.boolean("enabled", o.enabled);
  o.gate_position_m = tracker.number("gate_position_m", o.gate_position_m);
  o.max_coast_windows = tracker.integer("max_coast_windows", o.max_coast_windows);
  o.position_gain = tracker.number("position_gain", o.position_gain);
  o.velocity_gain = tracker.number("velocity_gain", o.velocity_gain);
  o.normal_gain = tracker.number("normal_gain", o.normal_gain);
  o.roll_gain = tracker.number("roll_gain", o.roll_gain);
  tracker.check(o);
}

// The event window and the skeleton's keys sit in `detect:` itself; the skeleton's field is
// min_pixels, its key min_skeleton_px.
void readWindowAndSkeleton(ConfigReader& det, detect::DetectionOptions& d) {
  const std::string mode = det.choice("window", "events", {"events", "time"});
  d.window.mode = mode == "time" ? detect::EventWindowOptions::Mode::kTime : detect::EventWindowOptions::Mode::kCount;
  d.window.events_per_window = det.integer("events_per_window", d.window.events_per_window);
  d.window.window_s = det.number("window_s", d.window.window_s);
  d.window.min_events = det.integer("min_events", d.window.min_events);
  d.skeleton.binarise_threshold = static_cast<float>(det.number("binarise_threshold", d.skeleton.binarise_threshold));
  d.skeleton.min_pixels = det.integer("min_skeleton_px", d.skeleton.min_pixels);
}

}  // namespace

detect::DetectionOptions readDetection(ConfigReader det, const DockingPortGeometry& port, std::uint64_t seed,
                                       std::optional<std::filesystem::path>& model) {
  detect::DetectionOptions d;
  d.ring_radius_m = port.ring_radius_m;
  d.markers.radius_m = port.marker_radius_m;
  d.markers.angles_deg = port.marker_angles_deg;
  d.markers.length_m = port.marker_length_m;
  d.use_markers = det.boolean("use_markers", d.use_markers);
  d.min_marker_contrast = det.number("min_marker_contrast", d.min_marker_contrast);
  if (det.has("model")) {
    const std::filesystem::path file = det.requiredPath("model");
    if (!std::filesystem::is_regular_file(file)) det.fail("model", "an existing ring-filter model file (" + file.string() + " is missing)");
    model = file;
  }
  readWindowAndSkeleton(det, d);
  d.track_roi = det.boolean("track_roi", d.track_roi);
  d.roi_scale = det.number("roi_scale", d.roi_scale);
  d.roi_margin_px = det.integer("roi_margin_px", d.roi_margin_px);
  ConfigReader ransac = det.section("ransac");
  readRansac(ransac, d.ransac);
  d.ransac.seed = seed;
  readRefine(det.section("refine"), d.refine);
  readTracker(det.section("tracker"), d.tracker);
  try {
    d.window.check();
    d.skeleton.check();
  } catch (const OptionError& e) {
    det.failAtField(e.field() == "min_pixels" ? "min_skeleton_px" : e.field(), e.expected(), e.got());
  }
  ransac.check(d.ransac);
  if (!(d.roi_scale >= 1.0)) det.fail("roi_scale", "a number >= 1");
  if (d.roi_margin_px < 0) det.fail("roi_margin_px", "an integer >= 0");
  return d;
}

}  // namespace leo::sim
