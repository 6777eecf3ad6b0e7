#include "leo/detect/ring_pose.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "leo/core/rng.h"

namespace leo::detect {
namespace {

// The image conic of a circle (independent of the code under test: H^-T diag(1, 1, -r²) H^-1).
Conic imageOfCircle(const Eigen::Matrix3d& K, const Eigen::Vector3d& centre, const Eigen::Matrix3d& R, double r) {
  Eigen::Matrix3d H;
  H << R.col(0), R.col(1), centre;
  H = K * H;
  const Eigen::Matrix3d Hi = H.inverse();
  return Hi.transpose() * Eigen::Vector3d(1, 1, -r * r).asDiagonal() * Hi;
}

TEST(RingPose, RecoversCentreAndOneNormalExactly) {
  Eigen::Matrix3d K;
  K << 243.24, 0, 172.5, 0, 243.24, 129.5, 0, 0, 1;
  RandomSequence rng(4, RngStream::kTest);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d centre(rng.uniform(-0.2, 0.2), rng.uniform(-0.15, 0.15), rng.uniform(0.4, 1.5));
    // A normal facing the camera within 60°.
    Eigen::Vector3d n =
        (-centre.normalized() + 0.8 * Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))).normalized();
    if (n.dot(-centre.normalized()) < 0.5) continue;
    const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix();
    const auto poses = circlePosesFromConic(imageOfCircle(K, centre, R, 0.1), K, 0.1);
    double best_centre = 1e9, best_normal = 1e9;
    for (const auto& p : poses) {
      if ((p.centre_cam - centre).norm() < best_centre) {
        best_centre = (p.centre_cam - centre).norm();
        best_normal = std::acos(std::clamp(p.normal_cam.dot(n), -1.0, 1.0));
      }
      EXPECT_LT(p.normal_cam.dot(p.centre_cam), 0.0);  // both face the camera
    }
    EXPECT_LT(best_centre, 1e-6) << "trial " << trial;
    EXPECT_LT(best_normal, 1e-6) << "trial " << trial;
    const Eigen::Vector3d img = K * centre;
    for (const auto& p : poses) {
      if ((p.centre_cam - centre).norm() < 1e-6) {
        EXPECT_LT((p.centre_px - img.head<2>() / img.z()).norm(), 1e-6);
      }
    }
  }
}

TEST(RingPose, RejectsConicsThatAreNotEllipses) {
  EXPECT_THROW(circlePosesFromConic(conicFromCoefficients(1, 0, -1, 0, 0, -1), Eigen::Matrix3d::Identity(), 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace leo::detect
