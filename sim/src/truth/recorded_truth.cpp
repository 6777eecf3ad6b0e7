#include "leo/sim/truth/recorded_truth.h"

#include <fmt/format.h>

#include <map>

#include "leo/core/error.h"
#include "leo/core/time.h"
#include "leo/eventcam/io/bench_bag.h"
#include "leo/sim/robot/recorded_trajectory.h"
#include "leo/sim/truth/ring_truth.h"

namespace leo::sim {
namespace fs = std::filesystem;
namespace {

Eigen::Isometry3d isometry(const eventcam::BagPose& p) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.translation() = Eigen::Vector3d(p.translation_m[0], p.translation_m[1], p.translation_m[2]);
  x.linear() =
      Eigen::Quaterniond(p.rotation_wxyz[0], p.rotation_wxyz[1], p.rotation_wxyz[2], p.rotation_wxyz[3]).normalized().toRotationMatrix();
  return x;
}

// base_from_tool through the latest transform of every frame (a tree: each child one parent).
std::optional<Eigen::Isometry3d> chain(const std::map<std::string, eventcam::BagTransform>& latest, const std::string& base,
                                       const std::string& tool) {
  Eigen::Isometry3d tool_in = Eigen::Isometry3d::Identity();
  std::string at = tool;
  for (size_t hops = 0; at != base; ++hops) {
    const auto it = latest.find(at);
    if (it == latest.end() || hops > latest.size()) return std::nullopt;
    tool_in = isometry(it->second.parent_from_child) * tool_in;
    at = it->second.parent;
  }
  return tool_in;
}

LabelRow label(const Scenario& s, const render::CameraModel& camera, std::int64_t t_ns, const Eigen::Isometry3d& base_from_flange) {
  const BenchGeometry& b = s.bench;
  const Eigen::Isometry3d cam_from_ring =
      b.world_from_cam.inverse() * b.world_from_base * base_from_flange * b.flange_from_mockup * b.mockup_from_ring;
  return {nsToSeconds(t_ns), computeRingTruth(camera, cam_from_ring, b.port)};
}

}  // namespace

std::vector<LabelRow> truthFromBag(const fs::path& bag, const Scenario& s, RecordedTruthSource source, const std::string& topic) {
  const render::CameraModel camera(s.bench.camera);
  std::vector<LabelRow> labels;
  if (source == RecordedTruthSource::kJointStates) {
    const std::string t = topic.empty() ? eventcam::kBagJointStatesTopic : topic;
    const auto states = eventcam::readJointStatesBag(bag, t);
    for (size_t k = 0; k < states.size(); ++k)
      labels.push_back(
          label(s, camera, states[k].t_ns, Ur5e::baseFromFlange(urJointsOf(states[k], fmt::format("{}:{}[{}]", bag.string(), t, k)))));
    return labels;
  }
  const std::string t = topic.empty() ? eventcam::kBagTfTopic : topic;
  const BagFrameNames& names = s.run.bag_frames;
  std::map<std::string, eventcam::BagTransform> latest;
  for (const auto& m : eventcam::readTransformsBag(bag, t)) {
    for (const auto& x : m.transforms) latest[x.child] = x;
    if (const auto base_from_tool = chain(latest, names.base, names.tool)) labels.push_back(label(s, camera, m.t_ns, *base_from_tool));
  }
  if (labels.empty())
    throw InputError(
        fmt::format("{}: no transform chain from '{}' to '{}' on {} (run.bag_frames names them)", bag.string(), names.base, names.tool, t));
  return labels;
}

}  // namespace leo::sim
