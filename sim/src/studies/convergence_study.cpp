#include "leo/sim/studies/convergence_study.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <algorithm>
#include <cctype>
#include <fstream>
#include <limits>
#include <optional>

#include "leo/core/atomic_file.h"
#include "leo/core/binary_state.h"
#include "leo/core/build_info.h"
#include "leo/core/error.h"
#include "leo/core/progress.h"
#include "leo/core/time.h"
#include "leo/eventcam/dvs.h"
#include "leo/sim/io/folder_name.h"
#include "leo/eventcam/io/event_files.h"
#include "leo/render/path_tracer.h"
#include "leo/sim/bench/bench_scene.h"
#include "leo/sim/config/config_reader.h"
#include "leo/sim/config/run_options_config.h"
#include "leo/sim/run/render_quality.h"
#include "leo/sim/run/render_schedule.h"
#include "leo/sim/run/run_manifest.h"
#include "leo/sim/run/sensor_chain.h"
#include "leo/sim/studies/convergence_report.h"

namespace leo::sim {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string RenderQuality::describe() const {
  const RunOptions& o = run;
  std::string d;
  if (o.adaptive_sampling.enabled) {
    const auto& a = o.adaptive_sampling;
    d = fmt::format("adaptive {}-{} spp to {} log error", a.min_samples_per_pixel, a.max_samples_per_pixel, a.target_log_error);
  } else {
    d = fmt::format("{} spp", o.samples_per_pixel);
  }
  d += fmt::format(", {}, lights: {}, depth {}", samplerName(o.sampler), lightSamplingName(o.light_sampling), o.max_depth);
  if (o.diffuse_filter_radius_px > 0)
    d += fmt::format(", diffuse filter {} px, {} of its paths", o.diffuse_filter_radius_px, o.diffuse_filter_path_share);
  return d;
}

void ConvergenceStudyOptions::checkWindow() const {
  if (!(std::isfinite(start_s) && end_s > start_s))
    throw InputError(fmt::format("study window: expected start < end, got {} .. {} s", start_s, end_s));
  if (!(rate_hz > 0.0 && rate_hz <= 1e5))
    throw InputError(fmt::format("--rate-hz: expected a rate in (0, 100000] frames/s, got {}", rate_hz));
  const double frames = (end_s - start_s) * rate_hz;
  if (frames < 2.0 || frames > 1e5)
    throw InputError(
        fmt::format("study window: expected 2 to 100000 frames, got {:.0f} ({} s at {} Hz)", frames, end_s - start_s, rate_hz));
}

void ConvergenceStudyOptions::check() const {
  checkWindow();
  if (qualities.empty()) throw InputError("study: expected at least one quality to compare with the reference");
  for (const auto& q : qualities) q.run.check();
  reference.run.check();
}

namespace {

struct QualityFrames {
  std::vector<std::int64_t> times_ns;
  std::vector<std::vector<float>> lux;  // sensor-plane illuminance, per frame
  double render_s = 0.0, mean_spp = 0.0;
};

struct CachedFrame {
  std::vector<float> luminance;
  std::vector<std::uint32_t> samples;
  double render_s = 0.0;
  // The adaptive time sampler's pace from the motion AOV (|∇log E · v|), which the cache does not
  // keep; NaN in frames rendered without it.
  double motion_log_rate_per_s = std::numeric_limits<double>::quiet_NaN();
};

void writeCachedFrame(const fs::path& file, const std::string& key, const CachedFrame& f) {
  writeFileAtomically(file, [&](std::ostream& out) {
    StateWriter w(out);
    w.tag("LEOCFR01");
    w.text(key);
    w.text(buildInfo().git_hash);
    w.value(f.render_s);
    w.value<std::uint64_t>(f.luminance.size());
    w.vector(f.luminance);
    w.vector(f.samples);
    // A trailing section, so that frames cached before it existed still read.
    if (!std::isnan(f.motion_log_rate_per_s)) {
      w.tag("MOTIONR1");
      w.value(f.motion_log_rate_per_s);
    }
  });
}

// The cached frame when it was made with this key (and by this build, unless any_build), else
// nothing: it is then rendered again.
std::optional<CachedFrame> readCachedFrame(const fs::path& file, const std::string& key, bool any_build) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  try {
    StateReader r(in, file.string());
    r.tag("LEOCFR01");
    if (r.text(1u << 24) != key) return std::nullopt;
    if (r.text(1u << 10) != buildInfo().git_hash && !any_build) return std::nullopt;
    CachedFrame f;
    f.render_s = r.value<double>();
    const auto pixels = r.value<std::uint64_t>();
    f.luminance = r.vector<float>(pixels);
    f.samples = r.vector<std::uint32_t>(pixels);
    if (in.peek() != std::char_traits<char>::eof()) {
      r.tag("MOTIONR1");
      f.motion_log_rate_per_s = r.value<double>();
    }
    return f;
  } catch (const InputError&) {
    return std::nullopt;
  }
}

// Each pixel's region over the window, from the object ids of one-sample renders of its first and
// last frames (a pixel that sees the port or the mock-up in either counts as that).
std::vector<std::uint8_t> imageRegions(const Scenario& s, const render::Scene& scene, const std::vector<std::int64_t>& times_ns,
                                       int threads) {
  render::RenderOptions ro;
  ro.samples_per_pixel = 1;
  ro.max_depth = 1;
  ro.threads = threads;
  const render::CameraModel camera(s.bench.camera);
  std::vector<std::uint8_t> region(static_cast<size_t>(camera.width()) * static_cast<size_t>(camera.height()), 0);
  for (std::int64_t t_ns : {times_ns.front(), times_ns.back()}) {
    render::Frame f = render::renderFrame(*scene.at(s.groupPosesAt(nsToSeconds(t_ns))), camera, s.bench.world_from_cam, ro);
    const std::vector<std::uint8_t> mockup = mockupMask(f);
    for (size_t i = 0; i < region.size(); ++i) {
      const bool port = f.object_id[i] == kPortBody || f.object_id[i] == kRing || f.object_id[i] == kMarkers;
      const auto r = static_cast<std::uint8_t>(port ? ImageRegion::kPort : mockup[i] ? ImageRegion::kMockup : ImageRegion::kRoom);
      region[i] = std::max(region[i], r);
    }
  }
  return region;
}

std::array<RegionAgreement, kImageRegions> regionAgreement(const std::vector<double>& counts, const std::vector<double>& ref_counts,
                                                           const std::vector<std::uint8_t>& region) {
  std::array<RegionAgreement, kImageRegions> out;
  for (int r = 0; r < kImageRegions; ++r) {
    std::vector<double> a, b;
    for (size_t i = 0; i < region.size(); ++i)
      if (region[i] == r) a.push_back(counts[i]), b.push_back(ref_counts[i]);
    double n = 0.0;
    for (double c : a) n += c;
    out[static_cast<size_t>(r)] = {static_cast<std::size_t>(n), pearsonCorrelation(a, b)};
  }
  return out;
}

constexpr std::int64_t kTimingBinNs = 10'000'000;

std::vector<std::int64_t> windowTimesNs(const ConvergenceStudyOptions& o, double rate_hz) {
  std::vector<std::int64_t> t;
  const auto n = static_cast<std::int64_t>(wholeSteps((o.end_s - o.start_s) * rate_hz));
  for (std::int64_t k = 0; k <= n; ++k) t.push_back(std::llround((o.start_s + static_cast<double>(k) / rate_hz) * kNsPerSecond));
  return t;
}

// One quality's frames over the window: on a fixed grid (the study's, or the quality's own rate), or
// when the quality's adaptive time sampling says, paced as leosim run paces it (run_simulate.cpp)
// from each frame's motion AOV and its change since the last frame.
QualityFrames renderQuality(const Scenario& s, const render::Scene& scene, const RenderQuality& q, const std::vector<std::int64_t>& grid_ns,
                            bool paced, const ConvergenceStudyOptions& o, const fs::path& folder) {
  const int threads = o.threads;
  RunOptions run = q.run;
  run.threads = threads;
  const render::RenderOptions ro = renderOptionsFor(s, run);
  const render::CameraModel camera(s.bench.camera);
  const SensorChain lens(s, s.dvs, false, std::nullopt);  // the run's lens, for the frames' sensor-plane lux
  nlohmann::json key_json = {{"config", s.resolved ? configToJson(*s.resolved) : nlohmann::json(nullptr)},
                             {"seed", s.seed},
                             {"variant", s.variant},
                             {"quality", renderQualityJson(run)}};
  // The motion AOV's instant feeds the still-sample cache other poses: its frames are other frames.
  if (paced) key_json["paced"] = true;
  const std::string base_key = key_json.dump();
  const std::int64_t start_ns = grid_ns.front(), end_ns = grid_ns.back();
  std::optional<RenderSchedule> schedule;
  if (paced) schedule.emplace(run.sampling, start_ns, end_ns, std::vector<std::int64_t>{});
  QualityFrames out;
  // Paced frames come at times not known ahead: progress goes by simulated time then.
  const std::uint64_t window_ms = static_cast<std::uint64_t>(std::llround(nsToSeconds(end_ns - start_ns) * 1e3));
  Progress progress("render " + q.name, schedule ? window_ms : grid_ns.size(), schedule ? "ms simulated" : "frames");
  double spp_sum = 0.0;
  render::StaticSampleCache still_samples;  // as leosim run renders: the same frames, and its cost
  std::int64_t t_ns = start_ns;
  for (size_t k = 0;; ++k) {
    const fs::path file = folder / fmt::format("{:06d}.bin", k);
    const std::string key = base_key + fmt::format("@{}", t_ns);
    std::optional<CachedFrame> frame = readCachedFrame(file, key, o.reuse_frames_from_other_builds);
    if (frame && schedule && std::isnan(frame->motion_log_rate_per_s)) frame.reset();
    if (!frame) {
      const double t = nsToSeconds(t_ns);
      const auto t0 = Clock::now();
      const auto instant =
          schedule ? scene.at(s.groupPosesAt(t), s.groupPosesAt(t + kMotionAovDtS), kMotionAovDtS) : scene.at(s.groupPosesAt(t));
      render::Frame f = render::renderFrame(*instant, camera, s.bench.world_from_cam, ro, &still_samples);
      const double render_s = std::chrono::duration<double>(Clock::now() - t0).count();
      double motion_rate = std::numeric_limits<double>::quiet_NaN();
      if (schedule) {
        std::vector<float> lux = f.luminance;
        lens.applyLens(lux);
        motion_rate =
            motionLogChangeRatePerS(lux, f.motion_px_s, camera.width(), camera.height(), s.dvs.darkIlluminanceLux(), run.sampling.quantile);
      }
      frame = CachedFrame{std::move(f.luminance), std::move(f.samples), render_s, motion_rate};
      writeCachedFrame(file, key, *frame);
    }
    out.render_s += frame->render_s;
    spp_sum += render::meanSamplesPerPixel(frame->samples);
    lens.applyLens(frame->luminance);
    const std::int64_t last_ns = out.times_ns.empty() ? t_ns : out.times_ns.back();
    out.times_ns.push_back(t_ns);
    out.lux.push_back(std::move(frame->luminance));
    std::int64_t next_ns = 0;
    if (!schedule) {
      progress.advance();
      if (k + 1 >= grid_ns.size()) break;
      next_ns = grid_ns[k + 1];
    } else {
      progress.advance(static_cast<std::uint64_t>(std::llround(nsToSeconds(t_ns - last_ns) * 1e3)));
      const size_t n = out.lux.size();
      const double rate = pacingLogRatePerS(frame->motion_log_rate_per_s, n > 1 ? &out.lux[n - 2] : nullptr, out.lux[n - 1],
                                            nsToSeconds(t_ns - last_ns), s.dvs.darkIlluminanceLux(), run.sampling.quantile);
      RenderReason why;
      if (!schedule->next(t_ns, rate, next_ns, why)) break;
    }
    t_ns = next_ns;
  }
  progress.finish();
  out.mean_spp = spp_sum / static_cast<double>(out.lux.size());
  return out;
}

eventcam::EventStream sense(const Scenario& s, const QualityFrames& frames, int threads, double& sensor_s) {
  eventcam::DvsOptions o = s.dvs;
  o.threads = threads;
  SensorChain sensor(s, o, false, std::nullopt);  // the frames are sensor-plane lux already
  eventcam::EventStream events;
  const auto t0 = Clock::now();
  for (size_t k = 0; k < frames.times_ns.size(); ++k) {
    const eventcam::EventStream batch = sensor.sense(frames.lux[k], {}, frames.times_ns[k]).events;
    events.insert(events.end(), batch.begin(), batch.end());
  }
  const eventcam::EventStream held = sensor.flushEvents();
  events.insert(events.end(), held.begin(), held.end());
  sensor_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return events;
}

}  // namespace

ConvergenceStudyOptions defaultConvergenceStudy(const Scenario& s, const std::vector<int>& fixed_spp, int reference_spp) {
  ConvergenceStudyOptions o;
  o.qualities.push_back({"scenario", s.run});
  for (int spp : fixed_spp) {
    RenderQuality q{fmt::format("spp{}", spp), s.run};
    q.run.samples_per_pixel = spp;
    q.run.sampler = render::SamplerKind::kIndependent;
    q.run.light_sampling = render::LightSampling::kPower;
    q.run.adaptive_sampling.enabled = false;
    o.qualities.push_back(q);
  }
  // The reference uses the long-standing independent sampler, so a fault in a newer sampler
  // cannot hide in its own reference, and a shadow ray to every light: picked by power, the
  // co-located light that lights the ring gets 0.6 % of the picks, under two a pixel at 256 spp.
  o.reference = {fmt::format("reference_spp{}_all_lights", reference_spp), s.run};
  o.reference.run.samples_per_pixel = reference_spp;
  o.reference.run.sampler = render::SamplerKind::kIndependent;
  o.reference.run.light_sampling = render::LightSampling::kAll;
  o.reference.run.adaptive_sampling.enabled = false;
  return o;
}

namespace {

// The study's manifest, written unfinished before the first frame.
RunManifest startStudyManifest(const Scenario& s, const ConvergenceStudyOptions& o, const fs::path& out) {
  RunManifest manifest("study convergence", s.source_file, s.resolved.get(), s.seed);
  nlohmann::json qualities = nlohmann::json::object();
  for (const auto& q : o.qualities) qualities[q.name] = renderQualityJson(q.run);
  manifest.set("study", {{"start_s", o.start_s},
                         {"end_s", o.end_s},
                         {"rate_hz", o.rate_hz},
                         {"own_time_sampling", o.own_time_sampling},
                         {"reference", {{o.reference.name, renderQualityJson(o.reference.run)}}},
                         {"qualities", qualities}});
  manifest.write(out, false);
  return manifest;
}

}  // namespace

std::vector<ConvergenceRow> runConvergenceStudy(const Scenario& s, const ConvergenceStudyOptions& o, const fs::path& out) {
  o.check();
  RunManifest manifest = startStudyManifest(s, o, out);

  const std::vector<std::int64_t> times = windowTimesNs(o, o.rate_hz);
  const render::Scene scene(buildBenchScene(s.bench, s.lighting, s.look));
  const double simulated_s = static_cast<double>(times.back() - times.front()) * kSecondsPerNs;
  const double threshold = 0.5 * (s.dvs.threshold_on + s.dvs.threshold_off);
  const int width = s.bench.camera.width_px, height = s.bench.camera.height_px;

  auto row = [&](const RenderQuality& q, const QualityFrames& frames, bool is_reference, double sensor_s,
                 const eventcam::EventStream& events) {
    ConvergenceRow r;
    r.name = q.name;
    r.quality = q.describe();
    r.is_reference = is_reference;
    r.events = eventCountStats(events, width, height);
    r.threshold = threshold;
    r.mean_spp = frames.mean_spp;
    r.frames = frames.lux.size();
    r.render_s = frames.render_s;
    r.sensor_s = sensor_s;
    r.simulated_s = simulated_s;
    return r;
  };

  spdlog::info("study convergence: {} frames of {} s .. {} s at {} Hz, reference {} ({})", times.size(), o.start_s, o.end_s, o.rate_hz,
               o.reference.name, o.reference.describe());
  const QualityFrames ref_frames = renderQuality(s, scene, o.reference, times, false, o, out / "frames" / o.reference.name);
  double ref_sensor_s = 0.0;
  const eventcam::EventStream ref_events = sense(s, ref_frames, o.threads, ref_sensor_s);
  const eventcam::EventFileInfo size{width, height};
  fs::create_directories(out / "events");
  eventcam::writeEvents(out / "events" / (o.reference.name + ".h5"), ref_events, size);
  const std::vector<double> ref_counts = eventCountsPerTile(ref_events, width, height, 1),
                            ref_counts4 = eventCountsPerTile(ref_events, width, height, 4);
  // Whole bins only, so the last one is not part-empty for every quality alike.
  const int time_bins = std::max(1, static_cast<int>((times.back() - times.front()) / kTimingBinNs));
  auto countsWhereAndWhen = [&](const eventcam::EventStream& e) {
    return eventCountsPerTileAndBin(e, width, height, 4, times.front(), kTimingBinNs, time_bins);
  };
  const std::vector<double> ref_counts_timed = countsWhereAndWhen(ref_events);
  const std::vector<std::uint8_t> regions = imageRegions(s, scene, times, o.threads);
  std::vector<ConvergenceRow> rows{row(o.reference, ref_frames, true, ref_sensor_s, ref_events)};
  rows[0].regions = regionAgreement(ref_counts, ref_counts, regions);

  for (const auto& q : o.qualities) {
    const bool paced = o.own_time_sampling && q.run.sampling.adaptive;
    const std::vector<std::int64_t> grid = o.own_time_sampling && !paced ? windowTimesNs(o, q.run.sampling.rate_hz) : times;
    const QualityFrames frames = renderQuality(s, scene, q, grid, paced, o, out / "frames" / q.name);
    double sensor_s = 0.0;
    const eventcam::EventStream events = sense(s, frames, o.threads, sensor_s);
    eventcam::writeEvents(out / "events" / (q.name + ".h5"), events, size);
    ConvergenceRow r = row(q, frames, false, sensor_s, events);
    const std::vector<double> counts = eventCountsPerTile(events, width, height, 1);
    r.count_correlation = pearsonCorrelation(counts, ref_counts);
    r.regions = regionAgreement(counts, ref_counts, regions);
    r.count_correlation_4x4 = pearsonCorrelation(eventCountsPerTile(events, width, height, 4), ref_counts4);
    r.count_correlation_4x4_10ms = pearsonCorrelation(countsWhereAndWhen(events), ref_counts_timed);
    // Frame against frame needs the same times; a paced quality's frames fall elsewhere.
    r.log_error_measured = frames.times_ns == ref_frames.times_ns;
    if (r.log_error_measured) r.log_error = logInputError(frames.lux, ref_frames.lux, s.dvs.darkIlluminanceLux(), 0.5 * threshold);
    rows.push_back(r);
  }
  writeConvergenceReport(out, rows, o);
  manifest.set("outputs", {{"table", "convergence.csv"},
                           {"report", "convergence.md"},
                           {"plot", "plots/convergence.png"},
                           {"events", "events/"},
                           {"frames", "frames/"}});
  manifest.write(out, true);
  return rows;
}

}  // namespace leo::sim

namespace leo::sim {

void readQualitiesFile(const fs::path& file, const Scenario& s, ConvergenceStudyOptions& o) {
  const ConfigNodePtr root_node = loadConfigFile(file);
  ConfigReader root(*root_node, "");
  o.qualities.clear();
  for (auto& [name, reader] : root.namedSections("qualities")) {
    if (!isFolderName(name)) root.fail("qualities", "names of letters, digits, '_', '-' and '.' (they name folders), got '" + name + "'");
    RenderQuality q{name, s.run};
    readRunOptions(reader, q.run);
    o.qualities.push_back(q);
  }
  if (o.qualities.empty()) root.fail("qualities", "a map of at least one named quality ({NAME: {samples_per_pixel: 16}, ...})");
  if (root.has("reference")) {
    ConfigReader ref = root.section("reference");
    o.reference.run = s.run;
    readRunOptions(ref, o.reference.run);
    o.reference.name = ref.string("name", kQualitiesFileReferenceName);
    if (!isFolderName(o.reference.name)) ref.fail("name", "a name of letters, digits, '_', '-' and '.' (it names folders)");
  }
  for (const auto& q : o.qualities)
    if (q.name == o.reference.name) root.fail("qualities", "names other than the reference's ('" + o.reference.name + "')");
  rejectUnusedKeys(*root_node);
}

}  // namespace leo::sim
