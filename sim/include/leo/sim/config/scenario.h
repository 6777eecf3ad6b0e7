#pragma once
// A scenario: the bench (camera, robot, mock-up, port), the trajectory and the seed, loaded from a
// YAML file and the files it extends. Loading validates everything, including the trajectory against
// the joint limits, so `leosim check` catches every mistake before any work starts.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "leo/detect/pipeline.h"
#include "leo/eventcam/aps.h"
#include "leo/eventcam/dvs.h"
#include "leo/eventcam/optics.h"
#include "leo/sim/bench/bench_geometry.h"
#include "leo/sim/bench/bench_scene.h"
#include "leo/sim/config/config_node.h"
#include "leo/sim/robot/joint_trajectory.h"
#include "leo/sim/run/run_options.h"
#include "leo/sim/robot/trajectory_spec.h"

namespace leo::sim {

struct Scenario {
  std::filesystem::path source_file;
  std::string name;
  std::uint64_t seed = 1;
  std::string camera_lens = "4.5mm";  // the preset bench.camera started from
  BenchGeometry bench;
  BenchLighting lighting;
  MockupLook look;
  eventcam::OpticsOptions optics;  // f_number comes from the camera
  eventcam::DvsOptions dvs;        // size and seed come from the camera and the scenario
  eventcam::ApsOptions aps;        // likewise
  bool aps_enabled = true;
  RunOptions run;
  detect::DetectionOptions detection;          // ring radius from the bench's port
  std::optional<std::filesystem::path> model;  // the ring filter; detection runs when given
  // "waypoints" (what a `trajectory:` section without a `generator` holds), a generator name, or
  // "none" (no `trajectory:`).
  std::string trajectory_kind = "waypoints";
  // What built the trajectory (the generator's options are those of trajectory_kind), for manifests.
  TrajectoryTiming trajectory_timing;
  TrajectoryGenerators trajectory_generators;
  std::optional<JointTrajectory> trajectory;
  ConfigNodePtr resolved;  // the merged document, for manifests
  // Changes made in code after loading (a lighting study's setting): part of a run's identity.
  std::string variant;

  // The trajectory, or a robot holding still at home when the file has none (a bench on its own).
  Joints jointsAt(double t_s) const { return trajectory ? trajectory->position(t_s) : bench.home_q; }
  Eigen::Isometry3d camFromRingAt(double t_s) const { return bench.camFromRing(jointsAt(t_s)); }
  Eigen::Isometry3d worldFromMockupAt(double t_s) const { return bench.worldFromMockup(jointsAt(t_s)); }
  // Every moving group's pose at t (mock-up and UR5e links), for Scene::at.
  render::GroupPoses groupPosesAt(double t_s) const { return benchGroupPoses(bench, jointsAt(t_s), look.render_robot); }
  // Velocity of the ring in the camera frame at t: of its centre (m/s) and its angular velocity
  // (rad/s), by central differences of the exact pose (the sampler uses it to pace renders).
  struct Twist {
    Eigen::Vector3d linear_m_s = Eigen::Vector3d::Zero();
    Eigen::Vector3d angular_rad_s = Eigen::Vector3d::Zero();
  };
  Twist ringVelocityInCamera(double t_s) const;
  double startTime() const { return trajectory ? trajectory->startTime() : 0.0; }
  double endTime() const { return trajectory ? trajectory->endTime() : 0.0; }
};

// Throws ConfigError (file:line:column: key '...': expected ..., got ...) on any bad input.
Scenario loadScenario(const std::filesystem::path& file);

}  // namespace leo::sim
