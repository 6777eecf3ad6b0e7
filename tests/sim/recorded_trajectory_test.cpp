// A recorded motion as a trajectory: it passes every recorded state exactly at its stamp, moves
// smoothly between them, and refuses states it cannot follow with the state named.
#include "leo/sim/robot/recorded_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "leo/core/error.h"
#include "leo/core/time.h"

namespace {
using leo::eventcam::BagJointState;

// A bench recording: epoch stamps, unevenly spaced (125 Hz with jitter), the driver's names with a
// prefix, in another order, and a gripper joint besides.
std::vector<BagJointState> recording() {
  std::vector<BagJointState> states;
  const std::int64_t epoch_ns = 1'700'000'000'000'000'000;
  std::int64_t t = epoch_ns;
  for (int k = 0; k < 60; ++k) {
    t += 8'000'000 + (k % 3) * 700'000;
    const double s = leo::nsToSeconds(t - epoch_ns);
    BagJointState st;
    st.t_ns = t;
    st.names = {"ur5e_elbow_joint",   "ur5e_shoulder_pan_joint", "ur5e_shoulder_lift_joint", "gripper_finger",
                "ur5e_wrist_1_joint", "ur5e_wrist_2_joint",      "ur5e_wrist_3_joint"};
    st.position_rad = {1.5 + 0.2 * std::sin(s), 0.1 * s, -1.2 + 0.05 * std::cos(3 * s), 0.04, -0.3, 1.57 + 0.1 * s, 0.2};
    states.push_back(st);
  }
  return states;
}

TEST(RecordedTrajectory, PassesEveryStateAtItsStampCountedFromTheFirst) {
  const auto states = recording();
  const auto traj = leo::sim::trajectoryFromJointStates(states, leo::sim::Ur5eLimits{}, "rec.bag:/joint_states");
  EXPECT_DOUBLE_EQ(traj.startTime(), 0.0);
  EXPECT_NEAR(traj.endTime(), leo::nsToSeconds(states.back().t_ns - states.front().t_ns), 1e-12);
  constexpr double kExact = 1e-12;  // rad: the sample itself, not an approximation to it
  for (const auto& s : states) {
    const leo::sim::Joints q = traj.position(leo::nsToSeconds(s.t_ns - states.front().t_ns));
    EXPECT_NEAR(q[0], s.position_rad[1], kExact);  // shoulder_pan
    EXPECT_NEAR(q[1], s.position_rad[2], kExact);  // shoulder_lift
    EXPECT_NEAR(q[2], s.position_rad[0], kExact);  // elbow
    EXPECT_NEAR(q[3], s.position_rad[4], kExact);
    EXPECT_NEAR(q[4], s.position_rad[5], kExact);
    EXPECT_NEAR(q[5], s.position_rad[6], kExact);
  }
  // Smooth between the samples: the velocity is continuous across a sample and near the true one.
  const double t = leo::nsToSeconds(states[20].t_ns - states.front().t_ns);
  constexpr double kAcross = 1e-7;
  EXPECT_LT((traj.velocity(t - kAcross) - traj.velocity(t + kAcross)).norm(), 1e-4);
  const double s20 = leo::nsToSeconds(states[20].t_ns - 1'700'000'000'000'000'000);
  EXPECT_NEAR(traj.velocity(t)[2], 0.2 * std::cos(s20), 2e-3);
}

TEST(RecordedTrajectory, AStateWithoutAJointOrPastTheRangeIsNamed) {
  auto states = recording();
  states[7].names[6] = "wrist_three";
  try {
    leo::sim::trajectoryFromJointStates(states, leo::sim::Ur5eLimits{}, "rec.bag:/joint_states");
    FAIL() << "no error";
  } catch (const leo::InputError& e) {
    EXPECT_STREQ(e.what(), "rec.bag:/joint_states[7]: no joint named 'wrist_3_joint' (expected the UR driver's six joint names)");
  }
  states = recording();
  states[9].position_rad[0] = 7.0;  // past ±360°
  try {
    leo::sim::trajectoryFromJointStates(states, leo::sim::Ur5eLimits{}, "rec.bag:/joint_states");
    FAIL() << "no error";
  } catch (const leo::OptionError& e) {
    EXPECT_EQ(e.field(), "rec.bag:/joint_states[9]");
  }
  EXPECT_THROW(leo::sim::trajectoryFromJointStates({states[0]}, leo::sim::Ur5eLimits{}, "one"), leo::InputError);
}

}  // namespace
