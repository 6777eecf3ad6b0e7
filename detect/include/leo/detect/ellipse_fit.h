#pragma once
// Direct least-squares ellipse fit (Fitzgibbon, Pilu & Fisher 1999) in the numerically stable form of
// Halíř & Flusser (1998), on centroid/scale-normalised points. OpenCV's fitEllipseDirect does the same
// but takes float points and returns a RotatedRect with its own angle convention; ground truth and
// RANSAC need double precision and the conic itself, so this is written here.
#include <optional>
#include <vector>

#include "leo/detect/conic.h"

namespace leo::detect {

// Isotropic normalisation (Hartley): centroid to the origin, mean distance √2. pixel_to_normalised
// maps homogeneous pixels to the normalised frame; a conic C_n found there is N^T C_n N in pixels.
struct PointNormalisation {
  Eigen::Matrix3d pixel_to_normalised;
  std::vector<Eigen::Vector2d> points;
};
std::optional<PointNormalisation> normalisePoints(const std::vector<Eigen::Vector2d>& points);

// nullopt when fewer than 6 points or the points admit no ellipse.
std::optional<Conic> fitEllipseConic(const std::vector<Eigen::Vector2d>& points);
std::optional<Ellipse> fitEllipse(const std::vector<Eigen::Vector2d>& points);

// Orthogonal-distance refinement (Levenberg–Marquardt over centre, axes and angle, numeric Jacobian):
// the algebraic fit is biased under noise; this is the maximum-likelihood ellipse for Gaussian
// pixel noise. Returns the start when it cannot improve.
Ellipse refineEllipseGeometric(const Ellipse& start, const std::vector<Eigen::Vector2d>& points, int iterations = 20);

}  // namespace leo::detect
