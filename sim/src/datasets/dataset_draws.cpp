#include "leo/sim/datasets/dataset_draws.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "leo/core/error.h"
#include "leo/core/rng.h"
#include "leo/sim/config/run_options_config.h"
#include "leo/sim/studies/lighting_study.h"
#include "leo/sim/bench/mockup_asset.h"

namespace leo::sim {
namespace {

DrawRange readRange(ConfigReader& r, const std::string& key, DrawRange fallback, double min, double max, const std::string& what) {
  const std::vector<double> v = r.numbers(key, std::vector<double>{fallback.lo, fallback.hi});
  if (v.size() != 2 || !(v[0] >= min && v[0] <= v[1] && v[1] <= max))
    r.fail(key, fmt::format("[lo, hi] with {} <= lo <= hi <= {} ({})", min, max, what));
  return {v[0], v[1]};
}

double readProbability(ConfigReader& r, const std::string& key, double fallback) {
  const double p = r.number(key, fallback);
  if (!(p >= 0.0 && p <= 1.0)) r.fail(key, "a probability in [0, 1]");
  return p;
}

constexpr int kMaxSensorDraws = 16;

// A `dvs` section of ranges over `fallback`'s.
DvsDrawRanges readDvsRanges(ConfigReader dvs, const DvsDrawRanges& fallback) {
  DvsDrawRanges d = fallback;
  d.threshold = readRange(dvs, "threshold", d.threshold, 0.01, 2.0, "natural-log contrast, ON and OFF drawn apart");
  d.leak_rate_hz = readRange(dvs, "leak_rate_hz", d.leak_rate_hz, 0.0, 100.0, "Hz, log-uniform");
  d.shot_noise_rate_hz = readRange(dvs, "shot_noise_rate_hz", d.shot_noise_rate_hz, 0.0, 100.0, "Hz, log-uniform");
  auto optionalRange = [&dvs](const std::string& key, std::optional<DrawRange>& range, double min, double max, const std::string& what) {
    if (dvs.has(key)) range = readRange(dvs, key, {}, min, max, what);
  };
  optionalRange("refractory_s", d.refractory_s, 0.0, 0.1, "s, log-uniform");
  optionalRange("reference_photocurrent_fa", d.reference_photocurrent_fa, 1.0, 1e8, "fA, log-uniform: the photoreceptor's bandwidth");
  optionalRange("jitter_s", d.jitter_s, 0.0, 0.01, "s, log-uniform");
  optionalRange("cutoff_hz", d.cutoff_hz, 1.0, 1e5, "Hz, log-uniform: the photoreceptor's cutoff at full intensity");
  optionalRange("threshold_sigma", d.threshold_sigma, 0.0, 1.0, "natural-log contrast, log-uniform: the per-pixel mismatch");
  optionalRange("latency_s", d.latency_s, 0.0, 0.01, "s, log-uniform: the readout's latency");
  return d;
}

double uniformIn(RandomSequence& rng, const DrawRange& range) { return rng.uniform(range.lo, range.hi); }
// Rates spread over decades: uniform in their logarithm.
double logUniformIn(RandomSequence& rng, const DrawRange& range) {
  return range.lo > 0.0 ? std::exp(rng.uniform(std::log(range.lo), std::log(range.hi))) : uniformIn(rng, range);
}

// Generated crinkled-Mylar mock-ups, made once per seed and shared by the sequences that wear them.
std::shared_ptr<const std::vector<render::GltfPrimitive>> crinkledMockup(const BenchGeometry& bench, std::uint64_t seed) {
  static std::mutex mutex;
  static std::map<std::uint64_t, std::shared_ptr<const std::vector<render::GltfPrimitive>>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& m = cache[seed];
  if (!m) {
    MylarMockupOptions o;
    o.seed = seed;
    o.port = bench.port;
    o.mockup_from_ring = bench.mockup_from_ring;
    m = std::make_shared<const std::vector<render::GltfPrimitive>>(makeMylarMockup(o));
  }
  return m;
}

}  // namespace

RandomSequencesSpec readRandomSequences(ConfigReader r) {
  RandomSequencesSpec spec;
  spec.count = r.integer("count", spec.count);
  if (spec.count < 1 || spec.count > 1000000) r.fail("count", "an integer in 1..1000000");
  spec.seed = r.unsignedInteger("seed", spec.seed);
  spec.base = std::make_shared<const Scenario>(loadScenario(r.requiredPath("scenario")));
  spec.run = spec.base->run;
  readRunOptions(r, spec.run);
  spec.duration_s = r.number("duration_s", spec.duration_s);
  if (!(spec.duration_s > 0.0 && spec.duration_s <= 600.0)) r.fail("duration_s", "a span in (0, 600] s");

  ConfigReader t = r.section("trajectory");
  spec.trajectory.box_min_cam_m = t.vector<3>("box_min_cam_m", spec.trajectory.box_min_cam_m);
  spec.trajectory.box_max_cam_m = t.vector<3>("box_max_cam_m", spec.trajectory.box_max_cam_m);
  spec.trajectory.max_yaw_deg = t.number("max_yaw_deg", spec.trajectory.max_yaw_deg);
  spec.trajectory.max_tilt_deg = t.number("max_tilt_deg", spec.trajectory.max_tilt_deg);
  spec.trajectory.waypoints = t.integer("waypoints", spec.trajectory.waypoints);
  spec.speed_m_s = readRange(t, "speed_m_s", spec.speed_m_s, 1e-4, 1.0, "m/s");
  spec.angular_speed_deg_s = readRange(t, "angular_speed_deg_s", spec.angular_speed_deg_s, 0.1, 180.0, "deg/s");
  {
    RandomTrajectoryOptions probe = spec.trajectory;
    probe.speed_m_s = spec.speed_m_s.lo, probe.angular_speed_deg_s = spec.angular_speed_deg_s.lo;
    t.check(probe);
  }

  ConfigReader sun = r.section("sun");
  spec.sun_probability = readProbability(sun, "probability", spec.base->lighting.sun ? spec.sun_probability : 0.0);
  if (spec.sun_probability > 0.0 && !spec.base->lighting.sun)
    sun.fail("probability", "0: the base scenario's sun is off, so there is none to draw");
  spec.sun_azimuth_deg = readRange(sun, "azimuth_deg", spec.sun_azimuth_deg, -360.0, 360.0, "degrees about world +z from +x");
  spec.sun_elevation_deg = readRange(sun, "elevation_deg", spec.sun_elevation_deg, -90.0, 90.0, "degrees above the world xy plane");
  spec.sun_illuminance_lux = readRange(sun, "illuminance_lux", spec.sun_illuminance_lux, 1.0, 1e6, "lux");

  spec.earthshine_scale = readRange(r, "earthshine_scale", spec.earthshine_scale, 0.0, 100.0, "factors on the panels' luminance");
  spec.colocated_probability =
      readProbability(r, "colocated_probability", spec.base->lighting.colocated ? spec.colocated_probability : 0.0);
  if (spec.colocated_probability > 0.0 && !spec.base->lighting.colocated)
    r.fail("colocated_probability", "0: the base scenario has no light beside the camera to switch on");

  ConfigReader aug = r.section("augmentation");
  std::vector<std::string> known;
  for (const auto& [name, material] : spec.base->look.augmentation.panels) known.push_back(name);
  spec.augmentation_probability = readProbability(aug, "probability", known.empty() ? 0.0 : spec.augmentation_probability);
  spec.panels = aug.strings("panels", known);
  for (const auto& p : spec.panels)
    if (std::find(known.begin(), known.end(), p) == known.end())
      aug.fail("panels", fmt::format("panels the base scene describes under mockup.augmentation.panels ({})", fmt::join(known, ", ")));
  if (spec.augmentation_probability > 0.0 && spec.panels.empty()) aug.fail("panels", "at least one panel when probability > 0");
  spec.placements = aug.strings("placements", spec.placements);
  for (const auto& p : spec.placements)
    if (p != "around_port" && p != "replace_mylar") aug.fail("placements", "a list of around_port, replace_mylar");
  if (spec.placements.empty()) aug.fail("placements", "at least one of around_port, replace_mylar");

  ConfigReader crinkled = r.section("crinkled_mylar");
  spec.crinkled_probability = readProbability(crinkled, "probability", spec.crinkled_probability);
  spec.crinkle_seeds = crinkled.integer("seeds", spec.crinkle_seeds);
  if (spec.crinkle_seeds < 1 || spec.crinkle_seeds > 1000) crinkled.fail("seeds", "an integer in 1..1000 (how many crinkle patterns)");

  spec.dvs = readDvsRanges(r.section("dvs"), spec.dvs);
  spec.events_per_window = readRange(r, "events_per_window", spec.events_per_window, 100, 1e7, "events");
  spec.port_absent_fraction = readProbability(r, "port_absent_fraction", spec.port_absent_fraction);
  spec.sensor_draws = r.integer("sensor_draws", spec.sensor_draws);
  if (spec.sensor_draws < 1 || spec.sensor_draws > kMaxSensorDraws)
    r.fail("sensor_draws", fmt::format("an integer in 1..{} (DVS draws over each rendered sequence)", kMaxSensorDraws));
  for (ConfigReader set : r.sectionList("more_sensors")) {
    SensorSet m;
    m.draws = set.integer("draws", m.draws);
    if (m.draws < 1) set.fail("draws", "an integer >= 1");
    m.dvs = readDvsRanges(set.section("dvs"), spec.dvs);
    spec.more_sensors.push_back(m);
    if (spec.totalSensorDraws() > kMaxSensorDraws)
      set.fail("draws", fmt::format("at most {} sensor draws a sequence in all, with sensor_draws", kMaxSensorDraws));
  }
  return spec;
}

namespace {

// The trajectory: redrawn until the arm reaches every pose (the box may hold poses it cannot). `t`
// ends as the options of the draw that was kept.
JointTrajectory drawTrajectory(const RandomSequencesSpec& spec, int i, RandomSequence& rng, RandomTrajectoryOptions& t) {
  const Scenario& base = *spec.base;
  for (int attempt = 0; attempt < 64; ++attempt) {
    t.seed = rng.nextU64() >> 1;
    t.speed_m_s = uniformIn(rng, spec.speed_m_s);
    t.angular_speed_deg_s = uniformIn(rng, spec.angular_speed_deg_s);
    try {
      return buildTrajectory(generateRandom(t), base.bench);
    } catch (const OptionError&) {
    }
  }
  throw InputError(fmt::format(
      "{}: random_sequences: no reachable trajectory in 64 draws for sequence {}; shrink trajectory.box_min_cam_m / box_max_cam_m",
      base.source_file.string(), i));
}

// The sun (where the base has one), the Earthshine scale and the co-located light, each said.
void drawLighting(const RandomSequencesSpec& spec, RandomSequence& rng, BenchLighting& lighting, std::vector<std::string>& said) {
  if (lighting.sun) {
    if (rng.uniform() < spec.sun_probability) {
      const double az = uniformIn(rng, spec.sun_azimuth_deg), el = uniformIn(rng, spec.sun_elevation_deg);
      lighting.sun->direction_to_sun_world = sunDirectionWorld(az, el);
      lighting.sun->illuminance_lux = uniformIn(rng, spec.sun_illuminance_lux);
      said.push_back(fmt::format("sun az {:.4g} el {:.4g} deg, {:.6g} lx", az, el, lighting.sun->illuminance_lux));
    } else {
      lighting.sun.reset();
      said.push_back("no sun");
    }
  }
  const double earthshine = uniformIn(rng, spec.earthshine_scale);
  scaleEarthshine(lighting, earthshine);
  said.push_back(fmt::format("earthshine x{:.4g}", earthshine));
  if (lighting.colocated && !(rng.uniform() < spec.colocated_probability)) lighting.colocated.reset();
  said.push_back(lighting.colocated ? "colocated on" : "colocated off");
}

// The DVS's thresholds and noise rates from `rng`; the other bias-dependent parameters, where the
// config gives their ranges, from `bias`.
void drawDvs(const DvsDrawRanges& spec, RandomSequence& rng, RandomSequence& bias, eventcam::DvsOptions& dvs,
             std::vector<std::string>& said) {
  dvs.threshold_on = uniformIn(rng, spec.threshold);
  dvs.threshold_off = uniformIn(rng, spec.threshold);
  dvs.leak_rate_hz = logUniformIn(rng, spec.leak_rate_hz);
  dvs.shot_noise_rate_hz = logUniformIn(rng, spec.shot_noise_rate_hz);
  said.push_back(fmt::format("dvs thresholds {:.4g}/{:.4g}, leak {:.4g} Hz, shot {:.4g} Hz", dvs.threshold_on, dvs.threshold_off,
                             dvs.leak_rate_hz, dvs.shot_noise_rate_hz));
  const std::pair<const std::optional<DrawRange>*, double*> drawn[] = {{&spec.refractory_s, &dvs.refractory_s},
                                                                       {&spec.reference_photocurrent_fa, &dvs.reference_photocurrent_fa},
                                                                       {&spec.jitter_s, &dvs.jitter_s}};
  for (const auto& [range, value] : drawn)
    if (*range) *value = logUniformIn(bias, **range);
  if (spec.refractory_s || spec.reference_photocurrent_fa || spec.jitter_s)
    said.push_back(fmt::format("dvs refractory {:.4g} s, reference photocurrent {:.4g} fA, jitter {:.4g} s", dvs.refractory_s,
                               dvs.reference_photocurrent_fa, dvs.jitter_s));
  const std::pair<const std::optional<DrawRange>*, double*> drawn_after[] = {
      {&spec.cutoff_hz, &dvs.cutoff_hz}, {&spec.threshold_sigma, &dvs.threshold_sigma}, {&spec.latency_s, &dvs.latency_s}};
  for (const auto& [range, value] : drawn_after)
    if (*range) *value = logUniformIn(bias, **range);
  if (spec.cutoff_hz || spec.threshold_sigma || spec.latency_s)
    said.push_back(fmt::format("dvs cutoff {:.4g} Hz, threshold mismatch {:.4g}, latency {:.4g} s", dvs.cutoff_hz, dvs.threshold_sigma,
                               dvs.latency_s));
}

// Sensor draw j ≥ 1 of sequence i, with `ranges`: every DVS draw again, a fresh seed and window
// size, on a stream of its own (index 2, j), so the sequence's own draws and its other sensor draws
// stay as they were.
SensorDraw drawMoreSensor(const RandomSequencesSpec& spec, const DvsDrawRanges& ranges, const std::string& from, int i, int j,
                          const eventcam::DvsOptions& first) {
  RandomSequence rng(spec.seed, RngStream::kDataset, static_cast<std::uint64_t>(i), 2, static_cast<std::uint64_t>(j));
  SensorDraw d;
  d.dvs = first;
  d.dvs.seed = rng.nextU64() >> 1;
  std::vector<std::string> said{fmt::format("dvs seed {}", d.dvs.seed)};
  drawDvs(ranges, rng, rng, d.dvs, said);
  d.events_per_window = static_cast<int>(std::lround(uniformIn(rng, spec.events_per_window)));
  said.push_back(fmt::format("{} events per window", d.events_per_window));
  d.describe = fmt::format("sensor draw {} of {}{}: {}", j + 1, spec.totalSensorDraws(), from, fmt::join(said, "; "));
  return d;
}

}  // namespace

int RandomSequencesSpec::totalSensorDraws() const {
  int n = sensor_draws;
  for (const SensorSet& m : more_sensors) n += m.draws;
  return n;
}

bool drawIsPortAbsent(int i, double fraction) {
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  const double u = (static_cast<double>(i) + 0.5) * golden;
  return u - std::floor(u) < fraction;
}

DrawnSequence drawSequence(const RandomSequencesSpec& spec, int i) {
  const Scenario& base = *spec.base;
  RandomSequence rng(spec.seed, RngStream::kDataset, static_cast<std::uint64_t>(i));
  DrawnSequence d;
  d.name = fmt::format("random_{:05d}", i);
  d.scenario = base;
  Scenario& s = d.scenario;
  s.seed = rng.nextU64() >> 1;  // a fresh seed for the DVS, APS and render draws of this sequence
  s.dvs.seed = s.aps.seed = s.seed;

  RandomTrajectoryOptions t = spec.trajectory;
  s.trajectory = drawTrajectory(spec, i, rng, t);
  s.trajectory_kind = "random";
  const double span = s.trajectory->endTime() - s.trajectory->startTime();
  const double start = s.trajectory->startTime() + std::max(0.0, span - spec.duration_s) * rng.uniform();
  d.run = spec.run;
  d.run.start_s = start;
  d.run.end_s = std::min(s.trajectory->endTime(), start + spec.duration_s);

  std::vector<std::string> said;
  said.push_back(fmt::format("trajectory seed {} at {:.4g} m/s, {:.4g} deg/s, window {:.6g}-{:.6g} s", t.seed, t.speed_m_s,
                             t.angular_speed_deg_s, d.run.start_s, d.run.end_s));
  drawLighting(spec, rng, s.lighting, said);

  if (rng.uniform() < spec.augmentation_probability) {
    const std::string& panel = spec.panels[rng.uniformInt(spec.panels.size())];
    const std::string& placement = spec.placements[rng.uniformInt(spec.placements.size())];
    s.look.augmentation.choose(
        panel, placement == "replace_mylar" ? Augmentation::Placement::kReplaceMylar : Augmentation::Placement::kAroundPort);
    said.push_back(fmt::format("augmentation {} ({})", panel, placement));
  }
  if (rng.uniform() < spec.crinkled_probability) {
    const std::uint64_t crinkle = 1001 + rng.uniformInt(static_cast<std::uint64_t>(spec.crinkle_seeds));
    s.look.model = crinkledMockup(base.bench, crinkle);
    s.look.model_file = fmt::format("generated crinkled Mylar, seed {}", crinkle);
    s.look.model_materials = {
        {"mylar", "mylar"}, {"aluminium", "aluminium"}, {"port_body", "port_body"}, {"retroreflective_tape", "retroreflective_tape"}};
    said.push_back(fmt::format("crinkled Mylar seed {}", crinkle));
  }
  {
    // The bias-dependent ones on their own stream (index 1 beside the sequence's), so that adding one
    // leaves the rest as drawn.
    RandomSequence bias(spec.seed, RngStream::kDataset, static_cast<std::uint64_t>(i), 1);
    drawDvs(spec.dvs, rng, bias, s.dvs, said);
  }
  d.events_per_window = static_cast<int>(std::lround(uniformIn(rng, spec.events_per_window)));
  said.push_back(fmt::format("{} events per window", d.events_per_window));
  // Decided apart from the random stream, so whatever else is drawn stays as it was.
  const bool port_absent = drawIsPortAbsent(i, spec.port_absent_fraction);
  if (port_absent) s.bench.port.present = false;
  said.push_back(port_absent ? "port absent" : "port present");

  d.describe = fmt::format("dataset draw {} of seed {}: {}", i, spec.seed, fmt::join(said, "; "));
  s.variant = d.describe;
  s.name = base.name + "_" + d.name;
  int j = 1;
  for (; j < spec.sensor_draws; ++j) d.more_sensor_draws.push_back(drawMoreSensor(spec, spec.dvs, "", i, j, s.dvs));
  for (size_t m = 0; m < spec.more_sensors.size(); ++m)
    for (int k = 0; k < spec.more_sensors[m].draws; ++k, ++j)
      d.more_sensor_draws.push_back(drawMoreSensor(spec, spec.more_sensors[m].dvs, fmt::format(" (more_sensors[{}])", m), i, j, s.dvs));
  return d;
}

}  // namespace leo::sim
