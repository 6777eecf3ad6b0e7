#pragma once
// The docking-port detector (seed paper, Algorithm 1): event window → histogram → CNN ring filter →
// binarise (γ_F) → skeleton (abort under γ_S) → RANSAC ellipse → ring pose. Each stage is timed.
#include <array>

#include "leo/detect/ellipse_ransac.h"
#include "leo/detect/event_window.h"
#include "leo/detect/ring_filter.h"
#include "leo/detect/ring_pose.h"
#include "leo/detect/skeleton.h"
#include "leo/render/camera_model.h"

namespace leo::detect {

struct DetectionOptions {
  EventWindowOptions window;
  SkeletonOptions skeleton;
  RansacEllipseOptions ransac;
  double ring_radius_m = 0.10;  // from the bench's DockingPortGeometry
  void check() const;
};

struct StageTimings {
  double histogram_ms = 0, filter_ms = 0, skeleton_ms = 0, ransac_ms = 0, pose_ms = 0, total_ms = 0;
};

struct WindowDetection {
  EventWindow window;
  bool found = false;
  Ellipse ellipse;                // undistorted pixel coordinates
  int inliers = 0, skeleton_pixels = 0;
  CirclePose pose, alternative;   // the two circle poses; `pose` keeps the normal closest to the last one
  StageTimings timing;
};

class DetectionPipeline {
 public:
  DetectionPipeline(const RingFilter& filter, const render::CameraModel& camera, const DetectionOptions& options);
  std::vector<WindowDetection> run(const eventcam::EventStream& events) const;
  WindowDetection detect(const eventcam::EventStream& events, const EventWindow& window, const Eigen::Vector3d* previous_normal) const;

 private:
  const RingFilter& filter_;
  const render::CameraModel& camera_;
  DetectionOptions options_;
};

}  // namespace leo::detect
