#include <fmt/format.h>

#include <cmath>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include "commands.h"
#include "leo/core/output_folder.h"
#include "leo/core/error.h"
#include "leo/render/path_tracer.h"
#include "leo/sim/bench/bench_scene.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/run/render_quality.h"

namespace leo::cli {
namespace {

struct RenderArgs {
  std::string scenario, out, preview;
  double time_s = 0.0;
  // Unset: the scenario's `run:` quality.
  std::optional<int> spp, max_depth;
  int threads = 0;
  double white_cd_m2 = 0.0;
  double shutter_s = 0.0;
};

// A preview exposure that keeps most of the image readable: the 99th percentile of luminance.
double autoWhite(const render::Frame& f) {
  std::vector<float> l(f.luminance);
  std::sort(l.begin(), l.end());
  const double p99 = l.empty() ? 1.0 : static_cast<double>(l[static_cast<size_t>(0.99 * static_cast<double>(l.size() - 1))]);
  return p99 > 0.0 ? p99 : 1.0;
}

int runRender(const RenderArgs& a) {
  if (!std::isfinite(a.time_s) || std::abs(a.time_s) > 1e6)
    throw InputError(fmt::format("--time: expected a finite time in seconds, got {}", a.time_s));
  const sim::Scenario s = sim::loadScenario(a.scenario);
  // The frame a run would render at this time: the scenario's quality unless a flag says otherwise.
  render::RenderOptions opts = sim::renderOptionsFor(s, s.run);
  if (a.spp) {
    opts.samples_per_pixel = *a.spp;
    opts.adaptive.enabled = false;  // a stated count is a fixed count
  }
  if (a.max_depth) opts.max_depth = *a.max_depth;
  if (a.threads > 0) opts.threads = a.threads;
  try {
    opts.check();
  } catch (const OptionError& e) {
    const std::string flag = e.field() == "samples_per_pixel" ? "spp" : e.field() == "max_depth" ? "max-depth" : e.field();
    throw InputError("--" + flag + ": expected " + e.expected() + ", got " + e.got());
  }
  if (!(std::filesystem::path(a.out).extension() == ".exr"))
    throw InputError("--out: expected a file name ending in .exr, got '" + a.out + "'");
  if (!(a.shutter_s >= 0.0 && a.shutter_s <= 10.0))
    throw InputError(fmt::format("--shutter-s: expected a duration in [0, 10] s, got {}", a.shutter_s));
  sim::checkBenchTextures(s.look);
  prepareOutputFile(a.out);
  if (!a.preview.empty()) prepareOutputFile(a.preview, "--preview");
  const auto t0 = std::chrono::steady_clock::now();
  const render::Scene scene(sim::buildBenchScene(s.bench, s.lighting, s.look));
  // An open shutter averages the frame over [t, t + shutter] (motion blur); otherwise an instant.
  const auto instant = a.shutter_s > 0.0
                           ? scene.during(s.groupPosesAt(a.time_s), s.groupPosesAt(a.time_s + a.shutter_s), a.shutter_s)
                           : scene.at(s.groupPosesAt(a.time_s), s.groupPosesAt(a.time_s + sim::kMotionAovDtS), sim::kMotionAovDtS);
  const render::CameraModel camera(s.bench.camera);
  render::Frame frame = render::renderFrame(*instant, camera, s.bench.world_from_cam, opts);
  sim::addBenchMasks(frame);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  render::writeFrameExr(a.out, frame);
  if (!a.preview.empty()) render::writePreviewPng(a.preview, frame, a.white_cd_m2 > 0.0 ? a.white_cd_m2 : autoWhite(frame));
  const float peak = *std::max_element(frame.luminance.begin(), frame.luminance.end());
  fmt::print("{}: t = {} s, {:.1f} spp, {:.1f} s; peak luminance {:.4g} cd/m²; wrote {}\n", s.name, a.time_s,
             render::meanSamplesPerPixel(frame.samples), seconds, peak, a.out);
  return 0;
}

}  // namespace

void addRenderCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("render", "Render one photometric frame (32-bit EXR: RGB in cd/m² units, Y, depth, normal, object id)");
  auto a = std::make_shared<RenderArgs>();
  cmd->add_option("SCENARIO", a->scenario, "Scenario or bench YAML")->required();
  cmd->add_option("-o,--out", a->out, "Output .exr")->required();
  cmd->add_option("--time", a->time_s, "Trajectory time in seconds");
  cmd->add_option("--spp", a->spp, "Samples per pixel, fixed (default: the scenario's run quality)");
  cmd->add_option("--shutter-s", a->shutter_s,
                  "Keep the shutter open this long from --time: the frame averages the motion (0: an instant)");
  cmd->add_option("--max-depth", a->max_depth, "Path length (default: the scenario's run.max_depth)");
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)");
  cmd->add_option("--preview", a->preview, "Also write a tone-mapped PNG preview here");
  cmd->add_option("--white-cd-m2", a->white_cd_m2, "Preview luminance shown as white (0: the 99th percentile)");
  cmd->callback([&action, a] { action = [a] { return runRender(*a); }; });
}

}  // namespace leo::cli
