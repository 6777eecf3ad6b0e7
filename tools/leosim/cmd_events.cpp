#include <fmt/format.h>

#include <memory>

#include "commands.h"
#include "leo/core/error.h"
#include "leo/core/progress.h"
#include "leo/eventcam/io/aps_files.h"
#include "leo/eventcam/io/event_files.h"
#include "leo/eventcam/io/frame_sequence.h"
#include "leo/sim/saturation_csv.h"
#include "leo/sim/scenario.h"

namespace leo::cli {

void addEventsCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("events", "Turn a folder of luminance frames into DAVIS-346 events, like v2e (EXR or 16-bit PNG + timestamps.csv)");
  struct Args {
    std::string frames, sensor, out, aps_out;
    double png_cd_m2_per_count = 1.0;
    int threads = 0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--frames", a->frames, "Folder with timestamps.csv ('file,t_s') and the frames")->required();
  cmd->add_option("--sensor", a->sensor, "Sensor (or scenario) YAML: camera, optics and DVS settings, seed")->required();
  cmd->add_option("-o,--out", a->out, "Event file: .h5, .txt, .npy or .aedat4")->required();
  cmd->add_option("--aps-out", a->aps_out, "Folder for APS frames (NNNNNN.png, .exr) and saturation.csv, at the sensor's APS rate");
  cmd->add_option("--png-cd-m2-per-count", a->png_cd_m2_per_count, "Luminance of one count of a 16-bit PNG (default 1)");
  cmd->add_option("--threads", a->threads, "Worker threads (default: all cores)");
  cmd->callback([&action, a] {
    action = [a] {
      eventcam::eventFormatForPath(a->out);  // reject a bad extension before any work
      if (!(a->png_cd_m2_per_count > 0.0)) throw InputError("--png-cd-m2-per-count: expected a number > 0, got " + std::to_string(a->png_cd_m2_per_count));
      const sim::Scenario s = sim::loadScenario(a->sensor);
      const auto frames = eventcam::readFrameIndex(a->frames);
      const render::CameraModel camera(s.bench.camera);
      eventcam::DvsOptions o = s.dvs;
      o.threads = a->threads;
      eventcam::DvsEmulator dvs(o);
      const auto cosines = eventcam::chiefRayCosines(camera.width(), camera.height(), camera.fx(), camera.principalPoint().x(), camera.principalPoint().y());
      eventcam::EventStream events;
      std::unique_ptr<eventcam::ApsRecorder> aps;
      std::vector<sim::SaturationRow> saturation;
      if (!a->aps_out.empty()) aps = std::make_unique<eventcam::ApsRecorder>(s.aps, std::llround(frames.front().t_s * 1e9));
      Progress progress("events", frames.size(), "frames");
      for (const auto& f : frames) {
        const std::int64_t t_ns = std::llround(f.t_s * 1e9);
        std::vector<float> lux = eventcam::readLuminanceFrame(f.file, camera.width(), camera.height(), a->png_cd_m2_per_count);
        eventcam::applyOptics(lux, cosines, s.optics);
        dvs.addFrame(lux, t_ns);
        const auto batch = dvs.takeEvents();
        events.insert(events.end(), batch.begin(), batch.end());
        if (aps) {
          std::vector<float> aps_lux = lux;
          if (s.aps.colour) {
            aps_lux = eventcam::readColourFrame(f.file, camera.width(), camera.height(), a->png_cd_m2_per_count);
            eventcam::applyOptics(aps_lux, cosines, s.optics, 3);
          }
          aps->addSubFrame(aps_lux, t_ns);
          for (const auto& frame : aps->takeFrames()) {
            const std::filesystem::path dir(a->aps_out);
            eventcam::writeApsPng(dir / fmt::format("{:06d}.png", frame.index), frame, s.aps.adc_bits);
            eventcam::writeApsExr(dir / fmt::format("{:06d}.exr", frame.index), frame);
            saturation.push_back({frame.index, static_cast<double>(frame.t_start_ns) * 1e-9, static_cast<double>(frame.t_end_ns) * 1e-9,
                                  frame.saturatedPercent(), std::nullopt, 0});
          }
        }
        progress.advance();
      }
      progress.finish();
      if (aps) {
        sim::writeSaturationCsv(std::filesystem::path(a->aps_out) / "saturation.csv", saturation);
        double mean = 0.0;
        for (const auto& r : saturation) mean += r.saturated_percent;
        fmt::print("APS: {} frames at {} Hz, {} s exposure; {:.2f} % of pixels saturated on average; wrote {}\n", saturation.size(), s.aps.frame_rate_hz,
                   s.aps.exposure_s, saturation.empty() ? 0.0 : mean / static_cast<double>(saturation.size()), a->aps_out);
      }
      eventcam::writeEvents(a->out, events, {camera.width(), camera.height()});
      std::size_t on = 0, noise = 0;
      for (const auto& e : events) on += e.polarity > 0, noise += e.label != eventcam::EventLabel::kSignal;
      const double span = frames.back().t_s - frames.front().t_s;
      fmt::print("{} frames over {:.4g} s → {} events ({:.4g} events/s; ON {}, OFF {}; noise {:.2f} %); wrote {}\n", frames.size(), span, events.size(),
                 static_cast<double>(events.size()) / span, on, events.size() - on,
                 events.empty() ? 0.0 : 100.0 * static_cast<double>(noise) / static_cast<double>(events.size()), a->out);
      return 0;
    };
  });
}

}  // namespace leo::cli
