#pragma once
// How `leosim run` samples a scenario: the time window, when to render (render_schedule.h) and at
// what quality, what to write, and how often to checkpoint for resuming.
#include <cstdint>
#include <string>
#include <vector>

#include "leo/render/path_tracer.h"
#include "leo/sim/run/render_schedule.h"

namespace leo::sim {

// `run.adaptive_sampling`'s keys: checked with the rest of the run's options (RunOptions::check),
// where a log floor of 0 stands for the sensor's dark level.
struct AdaptiveSamplingKeys {
  render::AdaptiveSamplingOptions& options;
  template <class Archive>
  void visit(Archive& a) {
    options.visit(a);
  }
};

// A run's adaptive sampling before its config says anything (RunOptions::adaptive_sampling): the
// converged-events quality's, 4 to 32 samples a pixel by the error of what the diffuse filter does
// not average (docs/render-quality.md).
inline render::AdaptiveSamplingOptions runAdaptiveSampling() {
  render::AdaptiveSamplingOptions o;
  o.enabled = true;
  o.min_samples_per_pixel = 4;
  o.max_samples_per_pixel = 32;
  o.target_log_error = 0.05;
  o.log_floor_cd_m2 = 0.0;
  return o;
}

// A run's frame times before its config says anything: 40 fixed frames a second, whose events are
// those of 400 (linear log interpolation between frames is exact for a pixel whose brightness
// changes one way).
inline TimeSamplingOptions runTimeSampling() {
  TimeSamplingOptions o;
  o.adaptive = false;
  o.rate_hz = 40.0;
  return o;
}

// The defaults are the converged-events quality (configs/presets/quality/converged_events.yaml
// states them), whose events of two render seeds agree per pixel at 0.97 on the bench; the
// quality shipped before it is configs/presets/quality/legacy_4spp.yaml.

// The frames a run's bag names in its /tf and message headers (base -> tool0 -> mock-up -> ring, and
// the camera in the world), as the bench's recordings name them unless a user's pipeline says otherwise.
struct BagFrameNames {
  std::string world = "world", base = "base", tool = "tool0", mockup = "mockup", ring = "ring", camera = "camera";
  void check() const;  // OptionError: an empty or repeated name
  template <class Archive>
  void visit(Archive& a) {
    a("world", world, "the bench's world frame (the camera's and the robot base's parent)");
    a("base", base, "the UR5e's base");
    a("tool", tool, "its flange (tool0, as the UR ROS driver names it)");
    a("mockup", mockup, "the mock-up, mounted on the flange");
    a("ring", ring, "the docking ring on the mock-up");
    a("camera", camera, "the DAVIS (also the frame of /dvs/events, /dvs/image_raw, /dvs/camera_info)");
  }
};

struct RunOptions {
  double start_s = 0.0;
  double end_s = -1.0;  // < 0: the trajectory's end
  TimeSamplingOptions sampling = runTimeSampling();
  int samples_per_pixel = 4;  // every pixel's count without adaptive sampling
  render::SamplerKind sampler = render::SamplerKind::kSobol;
  render::LightSampling light_sampling = render::LightSampling::kEstimated;
  // Per-pixel adaptive sampling (render/path_tracer.h), on. Its log floor is left at 0 here to mean
  // "the DVS's dark illuminance seen through the lens", the level below which the sensor's log
  // response flattens and render noise cannot become events; a run caps a pixel at 32 samples
  // (render's 256 is for single frames).
  render::AdaptiveSamplingOptions adaptive_sampling = runAdaptiveSampling();
  int max_depth = 4;
  int diffuse_filter_radius_px = 8;
  double diffuse_filter_path_share = 0.25;
  bool write_frames = false;               // frames/NNNNNN.exr
  std::vector<std::string> event_formats;  // besides events.h5: any of txt, npy, aedat4, bag
  BagFrameNames bag_frames;
  bool write_animation = true;  // plots/event_frames.avi
  double segment_s = 0.25;      // checkpoint interval (rounded to whole APS frames)
  // The path tracer's seed; 0: the scenario's. Two render seeds sensed by one DVS (same sensor
  // seed) measure how much of a run's events is render noise (`leosim study convergence`).
  std::uint64_t render_seed = 0;
  int threads = 0;
  // Not config keys: what the command line (or a dataset, study or benchmark, for the runs it owns) says.
  bool force = false;              // --force: past the run-size bound (run_size.h)
  bool replace_other_run = false;  // --replace: remove a run of other settings in the folder, finished or not
  void check() const;

  template <class Archive>
  void visit(Archive& a) {
    a("start_s", start_s, "the simulated window's start");
    a("end_s", end_s, "its end; < 0: the trajectory's end");
    a.inlined(sampling);
    a("samples_per_pixel", samples_per_pixel, "paths per pixel (without adaptive sampling)");
    a.choice(
        "sampler", sampler, {{"independent", render::SamplerKind::kIndependent}, {"sobol", render::SamplerKind::kSobol}},
        "where a path's numbers come from: Philox draws, or Owen-scrambled Sobol' points (better spread over the pixel and the lights); "
        "both keyed by (seed, pixel, sample), so that a pixel that sees the same thing in two frames gives the same value");
    a.choice("light_sampling", light_sampling,
             {{"power", render::LightSampling::kPower},
              {"all", render::LightSampling::kAll},
              {"all_at_first_vertex", render::LightSampling::kAllAtFirstVertex},
              {"estimated", render::LightSampling::kEstimated}},
             "next-event estimation: one light a vertex picked by power (the sun nine times in ten), a shadow ray to every light at every "
             "vertex, to every light where the camera ray lands and by power deeper, or `estimated`: to every light where the camera ray "
             "lands on a glossy surface, and at a diffuse vertex one light picked by the illuminance it would give there");
    AdaptiveSamplingKeys adaptive{adaptive_sampling};
    a.section("adaptive_sampling", adaptive, "per-pixel adaptive sampling");
    a("max_depth", max_depth, "path vertices");
    a("diffuse_filter_radius_px", diffuse_filter_radius_px,
      "where the camera sees a diffuse surface (the walls), the light it receives from other surfaces (the foil's reflections) and from "
      "the wide Earthshine panels is averaged over the pixels within this radius on the same flat piece of it; the sun's and the small "
      "lamp's light and sharp shadows stay per pixel; 0: off");
    a("diffuse_filter_path_share", diffuse_filter_path_share,
      "the share of the filtered surface's samples that trace its light from other surfaces, each weighted by the inverse (the filter averages the rest)");
    a("write_frames", write_frames, "`frames/NNNNNN.exr` with every AOV, and `frames/timestamps.csv`");
    a("event_formats", event_formats,
      "event files besides `events.h5`: any of `txt`, `npy`, `aedat4`, `bag` (ROS 1: the bench's topics, docs/outputs.md)");
    a.section("bag_frames", bag_frames, "the frame names of `events.bag`'s /tf and headers");
    a("write_animation", write_animation, "`plots/event_frames.avi`");
    a("segment_s", segment_s, "checkpoint interval for resuming (whole APS frames)");
    a("render_seed", render_seed, "the path tracer's seed; 0: the scenario's `seed` (which the sensor's noise keeps either way)");
  }
};

}  // namespace leo::sim
