#include "leo/sim/robot/recorded_trajectory.h"

#include <fmt/format.h>

#include <array>
#include <cstring>

#include "leo/core/error.h"
#include "leo/core/time.h"

namespace leo::sim {
namespace {

constexpr std::array<const char*, 6> kUrJointNames = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                                      "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// FNV-1a over the stamps and positions: which recording a run followed, whatever the bag's path.
std::uint64_t digest(const std::vector<eventcam::BagJointState>& states) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* p, size_t n) {
    for (size_t i = 0; i < n; ++i) h = (h ^ static_cast<const unsigned char*>(p)[i]) * 1099511628211ull;
  };
  for (const auto& s : states) {
    mix(&s.t_ns, sizeof s.t_ns);
    for (const double q : s.position_rad) mix(&q, sizeof q);
  }
  return h;
}

}  // namespace

Joints urJointsOf(const eventcam::BagJointState& state, const std::string& label) {
  Joints q;
  for (size_t j = 0; j < kUrJointNames.size(); ++j) {
    size_t found = state.names.size();
    for (size_t n = 0; n < state.names.size(); ++n)
      if (endsWith(state.names[n], kUrJointNames[j])) found = n;
    if (found == state.names.size())
      throw InputError(fmt::format("{}: no joint named '{}' (expected the UR driver's six joint names)", label, kUrJointNames[j]));
    q[static_cast<int>(j)] = state.position_rad[found];
  }
  return q;
}

JointTrajectory trajectoryFromJointStates(const std::vector<eventcam::BagJointState>& states, const Ur5eLimits& limits,
                                          const std::string& source) {
  if (states.size() < 2) throw InputError(fmt::format("{}: {} joint states; a trajectory needs at least 2", source, states.size()));
  std::vector<JointWaypoint> waypoints;
  const std::int64_t t0_ns = states.front().t_ns;
  for (size_t k = 0; k < states.size(); ++k) {
    const auto& s = states[k];
    JointWaypoint w;
    w.label = fmt::format("{}[{}]", source, k);
    w.q = urJointsOf(s, w.label);
    w.time_s = nsToSeconds(s.t_ns - t0_ns);
    waypoints.push_back(std::move(w));
  }
  return JointTrajectory::throughSamples(waypoints, limits);
}

void useRecordedTrajectory(Scenario& s, const std::filesystem::path& bag, const std::string& topic) {
  const std::vector<eventcam::BagJointState> states = eventcam::readJointStatesBag(bag, topic);
  s.trajectory = trajectoryFromJointStates(states, s.bench.limits, bag.string() + ":" + topic);
  s.trajectory_kind = "recorded";
  s.variant +=
      fmt::format("{}trajectory from {} joint states (fnv1a {:016x})", s.variant.empty() ? "" : "; ", states.size(), digest(states));
}

}  // namespace leo::sim
