#pragma once
// A recorded robot motion (a bench bag's /joint_states) as the scenario's trajectory: every state a
// waypoint at its stamp, counted from the first state's, through which the trajectory passes
// exactly (joint_trajectory.h). So a twin run follows the bench's own motion.
#include <filesystem>
#include <string>
#include <vector>

#include "leo/eventcam/io/bench_bag.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/robot/joint_trajectory.h"

namespace leo::sim {

// The six UR5e joints found by name (the UR driver's `shoulder_pan_joint` ... `wrist_3_joint`, with
// any prefix such as `ur5e_`); other joints in the messages are ignored. OptionError naming
// `source[k]` for a state that lacks one or is past the arm's joint range.
// The six UR5e joints of one state, found by name as above; InputError naming `label` without one.
Joints urJointsOf(const eventcam::BagJointState& state, const std::string& label);

JointTrajectory trajectoryFromJointStates(const std::vector<eventcam::BagJointState>& states, const Ur5eLimits& limits,
                                          const std::string& source);

// Replaces s's trajectory with the bag's, and marks the change in s.variant (a run's identity), by a
// digest of the states, so that a run resumes only from the same recording.
void useRecordedTrajectory(Scenario& s, const std::filesystem::path& bag, const std::string& topic = eventcam::kBagJointStatesTopic);

}  // namespace leo::sim
