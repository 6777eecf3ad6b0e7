#pragma once
// Exact ground truth of the docking ring in one camera view: its pose, its image ellipse (analytic
// when the camera has no distortion), the image of its 3D centre, and whether it can be seen.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "leo/detect/conic.h"
#include "leo/render/camera_model.h"
#include "leo/sim/bench/docking_port.h"

namespace leo::sim {

struct RingTruth {
  Eigen::Isometry3d cam_from_ring = Eigen::Isometry3d::Identity();
  bool in_front = false;                                // every point of the ring has z > 0 in the camera frame
  bool facing = false;                                  // the port's normal points towards the camera
  double fraction_in_image = 0.0;                       // of the centre line, by arc length
  bool visible = false;                                 // in front, facing, and at least half in the image
  bool ellipse_valid = false;                           // false when the ring is seen edge-on or is behind the camera
  bool ellipse_exact = false;                           // true: the analytic conic; false: a fit to distorted points
  detect::Ellipse ellipse;                              // image of the centre line
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  // projection of the ring's 3D centre
};

// The image conic of a circle of radius r in the ring's z = 0 plane, for an undistorted camera:
// C = H^-T diag(1, 1, -r²) H^-1 with H = K [r1 r2 t] the plane-to-image homography.
detect::Conic circleImageConic(const Eigen::Matrix3d& K, const Eigen::Isometry3d& cam_from_ring, double radius_m);

RingTruth computeRingTruth(const render::CameraModel& camera, const Eigen::Isometry3d& cam_from_ring, const DockingPortGeometry& port);

// Training labels: the ring's centre line drawn `thickness_px` wide (no anti-aliasing), and the three
// markers filled. CV_8U images of the camera's size, 255 on the label.
cv::Mat drawRingLabel(const render::CameraModel& camera, const Eigen::Isometry3d& cam_from_ring, const DockingPortGeometry& port,
                      int thickness_px = 3);
cv::Mat drawMarkerLabel(const render::CameraModel& camera, const Eigen::Isometry3d& cam_from_ring, const DockingPortGeometry& port);

}  // namespace leo::sim
