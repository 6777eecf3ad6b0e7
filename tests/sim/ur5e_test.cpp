#include "leo/sim/robot/ur5e.h"

#include <gtest/gtest.h>

#include "leo/core/rng.h"

namespace leo::sim {
namespace {

TEST(Ur5e, ForwardKinematicsAtZeroMatchesUniversalRobots) {
  const Eigen::Vector3d p = Ur5e::baseFromFlange(Joints::Zero()).translation();
  EXPECT_NEAR(p.x(), -0.8172, 1e-12);
  EXPECT_NEAR(p.y(), -0.2329, 1e-12);
  EXPECT_NEAR(p.z(), 0.0628, 1e-12);
}

TEST(Ur5e, LinkFramesChainToTheFlange) {
  Joints q;
  q << 0.3, -1.2, 1.1, -0.4, 1.3, 0.2;
  const auto links = Ur5e::baseFromLinks(q);
  EXPECT_TRUE(links[0].isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE(links[6].isApprox(Ur5e::baseFromFlange(q)));
  EXPECT_NEAR(links[1].translation().z(), 0.1625, 1e-12);  // shoulder height d1
}

TEST(Ur5e, InverseOfForwardRoundTripsOnRandomPoses) {
  RandomSequence rng(11, RngStream::kTest);
  int checked = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    Joints q;
    for (int j = 0; j < 6; ++j) q[j] = rng.uniform(-M_PI, M_PI);
    if (std::abs(std::sin(q[4])) < 1e-3) continue;  // wrist singularity: θ6 undetermined
    const Eigen::Isometry3d pose = Ur5e::baseFromFlange(q);
    const auto solutions = Ur5e::inverse(pose);
    ASSERT_FALSE(solutions.empty()) << "trial " << trial;
    EXPECT_LE(solutions.size(), 8u);
    bool found_original = false;
    for (const Joints& s : solutions) {
      EXPECT_LT((Ur5e::baseFromFlange(s).matrix() - pose.matrix()).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
      Joints d = s - q;
      for (int j = 0; j < 6; ++j) d[j] = std::remainder(d[j], 2.0 * M_PI);
      found_original = found_original || d.cwiseAbs().maxCoeff() < 1e-7;
    }
    EXPECT_TRUE(found_original) << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 990);
}

TEST(Ur5e, NearestSolutionFollowsTheReferenceAcrossTurns) {
  Joints q;
  q << 0.2 - 2 * M_PI, -1.0, 1.4, -0.9, 1.2, -0.3;  // base turned a full revolution
  const auto nearest = Ur5e::inverseNearest(Ur5e::baseFromFlange(q), q);
  ASSERT_TRUE(nearest);
  EXPECT_LT((*nearest - q).norm(), 1e-8);
}

TEST(Ur5e, UnreachablePoseHasNoSolution) {
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.0, 0.0, 0.3);
  EXPECT_TRUE(Ur5e::inverse(far).empty());
  EXPECT_FALSE(Ur5e::inverseNearest(far, Joints::Zero()));
}

}  // namespace
}  // namespace leo::sim
