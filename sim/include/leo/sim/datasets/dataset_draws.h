#pragma once
// Randomised training sequences: a dataset config may draw its sequences from ranges instead of
// listing them (`dataset.random_sequences`). Sequence i is a pure function of (seed, i): a seeded
// random smooth trajectory inside a box of the camera frame that the arm reaches, a window of it,
// the sun's direction and illuminance, the Earthshine level, the light beside the camera on or off,
// an augmentation panel and its placement, a crinkled-Mylar mock-up from one of several seeds, the
// DVS thresholds and noise rates (and, where the config asks, its refractory period, bandwidth and
// jitter), and the window size in events; an evenly spread share of the
// sequences has no port. So a build can be sharded and resumed, and a config change that keeps
// (seed, i) keeps sequence i. Where the config asks for several sensor draws, the DVS (its
// parameters, seed and window size) is drawn again over the same rendered frames: rendering is
// nearly all of a sequence's cost, and at a real sensor's noise the DVS decides much of what a
// window holds.
#include <optional>
#include <string>
#include <vector>

#include "leo/sim/config/config_reader.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/robot/trajectory_spec.h"

namespace leo::sim {

struct DrawRange {
  double lo = 0.0, hi = 0.0;
};

// What a DVS draw draws: thresholds and noise rates always; the other bias-set pixel parameters
// only where a range is given, from a stream of their own (so adding one leaves the rest as drawn).
struct DvsDrawRanges {
  DrawRange threshold{0.15, 0.30}, leak_rate_hz{0.003, 0.05}, shot_noise_rate_hz{0.0003, 0.005};
  std::optional<DrawRange> refractory_s, reference_photocurrent_fa, jitter_s;
  // The photoreceptor's bandwidth, the threshold mismatch and the readout latency likewise, drawn
  // after those.
  std::optional<DrawRange> cutoff_hz, threshold_sigma, latency_s;
};

// More DVS draws over each render with ranges of their own: a quieter sensor beside a noisy one, so
// that one model learns both.
struct SensorSet {
  int draws = 1;
  DvsDrawRanges dvs;  // the main ranges wherever the set gives none
};

struct RandomSequencesSpec {
  int count = 0;
  std::uint64_t seed = 1;
  std::shared_ptr<const Scenario> base;  // bench, sensor, quality; its own trajectory is not used
  RunOptions run;                        // the base's run settings with the config's run keys
  double duration_s = 1.0;               // each sequence's span
  RandomTrajectoryOptions trajectory;    // the box, angles and waypoint count; seed and speeds drawn
  DrawRange speed_m_s{0.03, 0.10}, angular_speed_deg_s{8.0, 25.0};
  double sun_probability = 0.7;  // the base's sun kept (moved, rescaled) or switched off
  DrawRange sun_azimuth_deg{60.0, 150.0}, sun_elevation_deg{0.0, 40.0}, sun_illuminance_lux{80000.0, 140000.0};
  DrawRange earthshine_scale{0.0, 1.5};
  double colocated_probability = 0.6;
  double augmentation_probability = 0.4;
  std::vector<std::string> panels;  // default: every panel the base scene describes
  std::vector<std::string> placements{"around_port", "replace_mylar"};
  double crinkled_probability = 0.3;  // the generated crinkled-Mylar mock-up instead of the box
  int crinkle_seeds = 16;             // ... from seeds 1001..1000 + crinkle_seeds
  DvsDrawRanges dvs;
  DrawRange events_per_window{10000, 40000};
  double port_absent_fraction = 0.15;   // that share of the sequences, in every shard (drawIsPortAbsent)
  int sensor_draws = 1;                 // DVS draws over each rendered sequence, the sequence's own first
  std::vector<SensorSet> more_sensors;  // then these, each set's draws with its own ranges
  int totalSensorDraws() const;
};

// Reads `dataset.random_sequences` (ConfigError with file:line:column on a bad value).
RandomSequencesSpec readRandomSequences(ConfigReader r);

// One more draw of the DVS over a sequence's rendered frames.
struct SensorDraw {
  eventcam::DvsOptions dvs;
  int events_per_window = 20000;
  std::string describe;
};

struct DrawnSequence {
  std::string name;  // random_NNNNN
  Scenario scenario;
  RunOptions run;
  int events_per_window = 20000;
  std::string describe;                       // every draw, for the run's manifest and identity
  std::vector<SensorDraw> more_sensor_draws;  // sensor_draws − 1 of them, each from its own stream
};
// Sequence i of the spec (throws InputError when no reachable trajectory was drawn in 64 tries).
DrawnSequence drawSequence(const RandomSequencesSpec& spec, int i);

// Whether draw i is one of the negatives (no port): frac((i + ½)·φ) < fraction, φ the golden
// ratio's fractional part. Any run of consecutive draws and any shard's stride (draws k, k + n,
// k + 2n, …) then holds the fraction to within a draw or two. A rational pattern does not: "every
// 1/fraction-th draw" at 0.15 repeats every 20 draws, so with shards of 1/60 each shard held no
// negative at all or nothing but negatives.
bool drawIsPortAbsent(int i, double fraction);

}  // namespace leo::sim
