#include "leo/sim/robot/joint_trajectory.h"

#include <gtest/gtest.h>

#include "leo/core/error.h"
#include "option_error.h"

namespace leo::sim {
namespace {
constexpr double kDeg = M_PI / 180.0;

JointWaypoint wp(std::initializer_list<double> deg, std::optional<double> t = std::nullopt, double pause = 0.0, std::string label = "w") {
  JointWaypoint w;
  int i = 0;
  for (double d : deg) w.q[i++] = d * kDeg;
  w.time_s = t;
  w.pause_s = pause;
  w.label = std::move(label);
  return w;
}

TEST(JointTrajectory, PassesThroughWaypointsWithContinuousVelocity) {
  const auto traj = JointTrajectory::fromWaypoints({wp({0, -90, 90, 0, 90, 0}, 0.0), wp({10, -80, 80, 5, 85, 3}, 1.0),
                                                    wp({25, -70, 60, 5, 80, -2}, 2.2), wp({30, -60, 50, 0, 75, 0}, 3.0)},
                                                   Ur5eLimits{});
  const std::vector<double> knots = traj.knotTimes();
  ASSERT_EQ(knots.size(), 4u);
  EXPECT_NEAR(traj.position(1.0)[0], 10 * kDeg, 1e-12);
  EXPECT_NEAR(traj.position(2.2)[2], 60 * kDeg, 1e-12);
  constexpr double h = 1e-7;
  for (double t : {1.0, 2.2}) {
    EXPECT_LT((traj.position(t - h) - traj.position(t + h)).norm(), 1e-5);
    EXPECT_LT((traj.velocity(t - h) - traj.velocity(t + h)).norm(), 1e-5);
    EXPECT_LT((traj.acceleration(t - h) - traj.acceleration(t + h)).norm(), 1e-4);
    // Velocity is the derivative of position.
    const Joints fd = (traj.position(t + 0.3 + h) - traj.position(t + 0.3 - h)) / (2 * h);
    EXPECT_LT((fd - traj.velocity(t + 0.3)).norm(), 1e-6);
  }
  EXPECT_GT(traj.velocity(1.0)[0], 0.0);  // moves through a monotone waypoint without stopping
  EXPECT_EQ(traj.velocity(3.0), Joints::Zero());
  EXPECT_EQ(traj.position(10.0), traj.position(3.0));  // holds at the end
}

TEST(JointTrajectory, PausesHoldStill) {
  const auto traj = JointTrajectory::fromWaypoints(
      {wp({0, -90, 90, 0, 90, 0}, 0.0), wp({20, -90, 90, 0, 90, 0}, 1.0, 0.5), wp({30, -90, 90, 0, 90, 0}, 2.0)}, Ur5eLimits{});
  EXPECT_NEAR(traj.position(1.2)[0], 20 * kDeg, 1e-12);
  EXPECT_NEAR(traj.velocity(1.3).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(traj.endTime(), 2.0);
}

TEST(JointTrajectory, DerivedTimesRespectTheLimits) {
  Ur5eLimits limits;
  const auto traj = JointTrajectory::fromWaypoints({wp({0, -90, 90, 0, 90, 0}), wp({90, -90, 90, 0, 90, 0}), wp({0, -60, 90, 0, 90, 0})},
                                                   limits, TrajectoryTiming{1.0, 0.05});
  double peak = 0.0;
  for (double t = 0.0; t <= traj.endTime(); t += 0.001) peak = std::max(peak, traj.velocity(t).cwiseAbs().maxCoeff());
  EXPECT_LE(peak, limits.speed_rad_s * (1 + 1e-9));
  EXPECT_GT(peak, 0.5 * limits.speed_rad_s);  // and not needlessly slow
}

TEST(JointTrajectory, SpeedViolationNamesWaypointAndJoint) {
  const OptionError e = leo::testing::optionErrorFrom([] {
    JointTrajectory::fromWaypoints(
        {wp({0, -90, 90, 0, 90, 0}, 0.0, 0, "waypoints[0]"), wp({0, -90, 90, 0, 90, 300}, 2.5, 0, "waypoints[1]")}, Ur5eLimits{});
  });
  EXPECT_EQ(e.field(), "waypoints[1]");
  // 300° in 2.5 s rest-to-rest peaks at 1.875 × 120 = 225°/s at mid-segment, while its peak
  // acceleration 5.77 × 300 / 2.5² = 277°/s² stays inside the 400°/s² limit.
  EXPECT_STREQ(e.what(),
               "key 'waypoints[1]': expected joint 6 (wrist_3) speed within 180 deg/s on the way here, got 225 deg/s at t = 1.25 s");
}

TEST(JointTrajectory, PositionAndTimeErrors) {
  EXPECT_STREQ(leo::testing::optionErrorFrom([] {
                 JointTrajectory::fromWaypoints({wp({0, 0, 400, 0, 0, 0}, 0.0, 0, "waypoints[0]")}, Ur5eLimits{});
               }).what(),
               "key 'waypoints[0]': expected joint 3 (elbow) within ±360 deg, got 400 deg");
  EXPECT_STREQ(
      leo::testing::optionErrorFrom([] {
        JointTrajectory::fromWaypoints({wp({0, 0, 0, 0, 0, 0}, 2.0), wp({1, 0, 0, 0, 0, 0}, 1.5, 0, "waypoints[1]")}, Ur5eLimits{});
      }).what(),
      "key 'waypoints[1].time_s': expected a time after the previous waypoint's 2 s, got 1.5");
  Ur5eLimits slow;
  slow.acceleration_rad_s2 = 10 * kDeg;
  const std::string too_fast =
      leo::testing::optionErrorFrom([&] {
        JointTrajectory::fromWaypoints({wp({0, 0, 0, 0, 0, 0}, 0.0), wp({0, 30, 0, 0, 0, 0}, 1.0, 0, "waypoints[1]")}, slow);
      }).what();
  EXPECT_EQ(too_fast.rfind("key 'waypoints[1]': expected joint 2 (shoulder) acceleration within 10 deg/s^2", 0), 0u) << too_fast;
}

}  // namespace
}  // namespace leo::sim
