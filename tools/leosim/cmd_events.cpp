#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <memory>

#include "commands.h"
#include "leo/core/output_folder.h"
#include "leo/core/error.h"
#include "leo/core/progress.h"
#include "leo/eventcam/dvs_presets.h"
#include "leo/eventcam/io/event_files.h"
#include "leo/eventcam/io/frame_source.h"
#include "leo/render/camera_model.h"
#include "leo/sim/run/frames_to_events.h"
#include "leo/sim/run/saturation_csv.h"
#include "leo/sim/config/scenario.h"

namespace leo::cli {
namespace {

// The frame source's option names as this command spells them.
std::string flagFor(const std::string& field) {
  if (field == "cd_m2_per_count") return "--cd-m2-per-count";
  if (field == "slowmotion_factor") return "--input-slowmotion-factor";
  return "--" + field;
}

}  // namespace

void addEventsCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand(
      "events", "Turn frames into DAVIS-346 events, like v2e: a folder of EXR/PNG/TIFF frames (a run's frames/ as it is) or a video");
  struct Args {
    std::string frames, sensor, out, aps_out, preset;
    eventcam::FrameSourceOptions source;
    double old_png_cd_m2_per_count = 0.0;
    int threads = 0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("-i,--input,--frames", a->frames,
                  "Folder of frames (timestamps.csv 'file,t_s', or --fps) or a video file (.mp4 .avi .mov .mkv ...)")
      ->required();
  cmd->add_option("--sensor", a->sensor, "Sensor (or scenario) YAML: camera, optics and DVS settings, seed (configs/sensors/davis346.yaml)")
      ->required();
  cmd->add_option("--preset", a->preset, "v2e's DVS parameters over the sensor file's: v2e-clean or v2e-noisy (its --dvs_params)")
      ->check(CLI::IsMember(eventcam::dvsPresetNames()));
  cmd->add_option("-o,--out", a->out, "Event file: .h5, .txt, .npy, .aedat4 or .bag (ROS 1, /dvs/events)")->required();
  cmd->add_option("--aps-out", a->aps_out, "Folder for APS frames (NNNNNN.png, .exr) and saturation.csv, at the sensor's APS rate");
  cmd->add_option("--channel", a->source.channel,
                  "EXR/TIFF channel holding luminance (default: Y, else from R G B, else the only channel)");
  cmd->add_option("--cd-m2-per-count", a->source.cd_m2_per_count, "Luminance of one linear count of an integer image or video");
  cmd->add_option("--png-cd-m2-per-count", a->old_png_cd_m2_per_count, "Old name of --cd-m2-per-count")->group("");
  cmd->add_flag("--linear", a->source.linear, "8-bit images and video hold linear counts (default: sRGB-encoded)");
  cmd->add_option("--fps", a->source.fps, "Frame rate of a folder without timestamps.csv, or of a video instead of its container times");
  cmd->add_option("--input-slowmotion-factor", a->source.slowmotion_factor,
                  "The input is slowed down by this factor: its times are divided by it (as v2e)");
  cmd->add_flag("--resize", a->source.resize, "Resize frames of another size to the sensor's (v2e does so always)");
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)");
  cmd->callback([&action, a] {
    action = [a] {
      eventcam::eventFormatForPath(a->out);  // reject a bad extension before any work
      if (a->old_png_cd_m2_per_count != 0.0) {
        spdlog::warn("--png-cd-m2-per-count is now --cd-m2-per-count (it covers 8-bit images and videos too); the old name still works");
        a->source.cd_m2_per_count = a->old_png_cd_m2_per_count;
      }
      if (a->threads < 0) throw InputError(fmt::format("--threads: expected an integer >= 0, got {}", a->threads));
      const sim::Scenario s = sim::loadScenario(a->sensor);
      const eventcam::DvsOptions dvs = a->preset.empty() ? s.dvs : eventcam::withDvsPreset(s.dvs, a->preset);
      const render::CameraModel camera(s.bench.camera);
      eventcam::FrameSourceOptions so = a->source;
      so.width = camera.width(), so.height = camera.height();
      so.colour = !a->aps_out.empty() && s.aps.colour;
      std::unique_ptr<eventcam::FrameSource> source;
      try {
        source = eventcam::openFrameSource(a->frames, so);
      } catch (const OptionError& e) {
        throw InputError(fmt::format("{}: expected {}, got {}", flagFor(e.field()), e.expected(), e.got()));
      }
      prepareOutputFile(a->out);
      if (!a->aps_out.empty()) prepareOutputFolder(a->aps_out, "--aps-out");
      Progress progress("events", source->expectedFrames(), "frames");
      sim::FramesToEventsOptions fo;
      fo.aps_out = a->aps_out;
      fo.threads = a->threads;
      fo.on_frame = [&progress] { progress.advance(); };
      const sim::FramesToEventsResult r = sim::framesToEvents(*source, s, dvs, fo);
      progress.finish();
      if (!a->aps_out.empty()) {
        sim::writeSaturationCsv(std::filesystem::path(a->aps_out) / "saturation.csv", r.saturation);
        double mean = 0.0;
        for (const auto& row : r.saturation) mean += row.saturated_percent;
        fmt::print("APS: {} frames at {} Hz, {} s exposure; {:.2f} % of pixels saturated on average; wrote {}\n", r.saturation.size(),
                   s.aps.frame_rate_hz, s.aps.exposure_s, r.saturation.empty() ? 0.0 : mean / static_cast<double>(r.saturation.size()),
                   a->aps_out);
      }
      eventcam::writeEvents(a->out, r.events, {camera.width(), camera.height()});
      std::size_t on = 0, noise = 0;
      for (const auto& e : r.events) on += e.polarity > 0, noise += e.label != eventcam::EventLabel::kSignal;
      const double span = r.last_t_s - r.first_t_s;
      fmt::print("{} over {:.4g} s → {} events ({:.4g} events/s; ON {}, OFF {}; noise {:.2f} %); wrote {}\n", source->description(), span,
                 r.events.size(), static_cast<double>(r.events.size()) / span, on, r.events.size() - on,
                 r.events.empty() ? 0.0 : 100.0 * static_cast<double>(noise) / static_cast<double>(r.events.size()), a->out);
      return 0;
    };
  });
}

}  // namespace leo::cli
