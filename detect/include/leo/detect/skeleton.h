#pragma once
// Step 3 of the pipeline: binarise the ring filter's output at γ_F and thin it to one pixel wide
// (Zhang–Suen, OpenCV ximgproc); the skeleton pixels are RANSAC's input.
#include <Eigen/Core>
#include <vector>

namespace leo::detect {

struct SkeletonOptions {
  float binarise_threshold = 0.5f;  // γ_F, on the filter's [0, 1] output
  int min_skeleton_px = 40;         // γ_S: fewer skeleton pixels and the window is skipped
  void check() const;

  template <class Archive>
  void visit(Archive& a) {
    a("binarise_threshold", binarise_threshold, "γ_F, on the ring filter's [0, 1] output");
    a("min_skeleton_px", min_skeleton_px, "γ_S: fewer skeleton pixels and the window is skipped");
  }
};

// probability: width × height in [0, 1]. Returns skeleton pixel centres (empty when below γ_S).
std::vector<Eigen::Vector2d> skeletonPoints(const std::vector<float>& probability, int width, int height, const SkeletonOptions& options);

}  // namespace leo::detect
