#pragma once
// The 3D pose of a circle of known radius from its image conic: exact back-projection of the
// viewing cone. Two circular sections of the cone exist, so two poses come back; the true one is
// resolved by other cues (markers, tracking). Also gives the image of the recovered 3D centre,
// which under perspective is not the ellipse centre.
#include <Eigen/Core>
#include <array>

#include "leo/detect/conic.h"

namespace leo::detect {

struct CirclePose {
  Eigen::Vector3d centre_cam = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d normal_cam = Eigen::Vector3d::Zero();  // unit, pointing towards the camera
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();   // projection of centre_cam
};

// conic_px: the ellipse as a conic in undistorted pixel coordinates; K the camera matrix.
// Throws std::invalid_argument when the conic is not an ellipse seen in front of the camera.
std::array<CirclePose, 2> circlePosesFromConic(const Conic& conic_px, const Eigen::Matrix3d& K, double radius_m);

}  // namespace leo::detect
