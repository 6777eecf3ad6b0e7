#pragma once
// The ring's ground truth of a bench recording, by the same truth code as a run: the robot's pose
// from the bag (its /joint_states through the UR5e's kinematics, or its /tf chain from the base to
// the flange), the rest from the scenario's bench (hand-eye world_from_cam, world_from_base, the
// mock-up's mount and the port's CAD). So a real recording is scored exactly as a rendered one.
#include <filesystem>
#include <string>
#include <vector>

#include "leo/sim/config/scenario.h"
#include "leo/sim/truth/labels_csv.h"

namespace leo::sim {

enum class RecordedTruthSource { kJointStates, kTf };

// One label per joint state (or /tf message holding the chain), at its stamp (s, as the bag's
// events are timed). topic empty: /joint_states or /tf.
std::vector<LabelRow> truthFromBag(const std::filesystem::path& bag, const Scenario& s, RecordedTruthSource source,
                                   const std::string& topic = "");

}  // namespace leo::sim
