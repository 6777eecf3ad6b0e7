#include "leo/detect/ellipse_ransac.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "leo/core/error.h"
#include "leo/core/rng.h"
#include "leo/detect/ellipse_fit.h"

namespace leo::detect {
namespace {

std::string num(double v) { return fmt::format("{}", v); }

bool plausible(const Ellipse& e, const RansacEllipseOptions& o) {
  return e.semi_minor_px >= o.min_semi_minor_px && e.semi_major_px <= o.max_semi_major_px &&
         e.semi_minor_px >= o.min_axis_ratio * e.semi_major_px;
}

std::vector<int> inliersOf(const Conic& c, const std::vector<Eigen::Vector2d>& points, double threshold) {
  std::vector<int> in;
  for (size_t i = 0; i < points.size(); ++i)
    if (sampsonDistance(c, points[i]) < threshold) in.push_back(static_cast<int>(i));
  return in;
}

// The fraction of `sectors` equal sectors of eccentric angle that hold at least one inlier.
double coverage(const Ellipse& e, const std::vector<Eigen::Vector2d>& points, const std::vector<int>& inliers, int sectors) {
  if (sectors <= 0) return 1.0;
  const double ca = std::cos(e.angle_rad), sa = std::sin(e.angle_rad);
  std::vector<char> hit(static_cast<size_t>(sectors), 0);
  for (int i : inliers) {
    const Eigen::Vector2d d = points[static_cast<size_t>(i)] - e.centre_px;
    const double u = (ca * d.x() + sa * d.y()) / e.semi_major_px, v = (-sa * d.x() + ca * d.y()) / e.semi_minor_px;
    const double t = (std::atan2(v, u) + M_PI) / (2.0 * M_PI);
    hit[static_cast<size_t>(std::clamp(static_cast<int>(t * sectors), 0, sectors - 1))] = 1;
  }
  return static_cast<double>(std::count(hit.begin(), hit.end(), 1)) / sectors;
}

// The ranking: inliers × coverage² (RansacEllipseOptions::coverage_sectors).
double score(std::size_t inliers, double coverage) { return static_cast<double>(inliers) * coverage * coverage; }
double score(const EllipseDetection& d) { return score(static_cast<std::size_t>(d.inliers), d.coverage); }

}  // namespace

void RansacEllipseOptions::check() const {
  if (max_iterations < 1) throw OptionError("max_iterations", "an integer >= 1", std::to_string(max_iterations));
  if (!(confidence > 0.0 && confidence < 1.0)) throw OptionError("confidence", "a number in (0, 1)", num(confidence));
  if (!(inlier_threshold_px > 0.0)) throw OptionError("inlier_threshold_px", "a number > 0", num(inlier_threshold_px));
  if (min_inliers < 6)
    throw OptionError("min_inliers", "an integer >= 6 (a conic needs 5 points, a check one more)", std::to_string(min_inliers));
  if (!(min_inlier_fraction >= 0.0 && min_inlier_fraction <= 1.0))
    throw OptionError("min_inlier_fraction", "a number in [0, 1]", num(min_inlier_fraction));
  if (!(min_axis_ratio > 0.0 && min_axis_ratio <= 1.0)) throw OptionError("min_axis_ratio", "a number in (0, 1]", num(min_axis_ratio));
  if (!(min_semi_minor_px > 0.0)) throw OptionError("min_semi_minor_px", "a number > 0", num(min_semi_minor_px));
  if (!(max_semi_major_px > min_semi_minor_px))
    throw OptionError("max_semi_major_px", "a number > min_semi_minor_px", num(max_semi_major_px));
  if (refinement_rounds < 0) throw OptionError("refinement_rounds", "an integer >= 0", std::to_string(refinement_rounds));
  if (coverage_sectors < 0 || coverage_sectors > 360)
    throw OptionError("coverage_sectors", "an integer in 0..360", std::to_string(coverage_sectors));
}

std::optional<EllipseDetection> ransacEllipse(const std::vector<Eigen::Vector2d>& points, const RansacEllipseOptions& o) {
  o.check();
  const size_t n = points.size();
  if (n < static_cast<size_t>(o.min_inliers) || n < 6) return std::nullopt;

  const auto norm = normalisePoints(points);
  if (!norm) return std::nullopt;
  const std::vector<Eigen::Vector2d>& q = norm->points;
  const Eigen::Matrix3d& N = norm->pixel_to_normalised;

  const size_t needed =
      std::max<size_t>(static_cast<size_t>(o.min_inliers), static_cast<size_t>(std::ceil(o.min_inlier_fraction * static_cast<double>(n))));
  RandomSequence rng(o.seed, RngStream::kRansac, n);
  std::optional<EllipseDetection> best;
  int iteration_budget = o.max_iterations;
  int it = 0;
  for (; it < iteration_budget; ++it) {
    int idx[5];
    for (int s = 0; s < 5; ++s) {
      bool fresh;
      do {
        idx[s] = static_cast<int>(rng.uniformInt(n));
        fresh = std::find(idx, idx + s, idx[s]) == idx + s;
      } while (!fresh);
    }
    // A x² + B xy + C y² + D x + E y = -1 (F = 1, safe: the origin is the data's centroid, inside
    // any ellipse the data lie on, so F ≠ 0).
    Eigen::Matrix<double, 5, 5> A;
    Eigen::Matrix<double, 5, 1> b = -Eigen::Matrix<double, 5, 1>::Ones();
    for (int s = 0; s < 5; ++s) {
      const Eigen::Vector2d& p = q[static_cast<size_t>(idx[s])];
      A.row(s) << p.x() * p.x(), p.x() * p.y(), p.y() * p.y(), p.x(), p.y();
    }
    const Eigen::FullPivLU<Eigen::Matrix<double, 5, 5>> lu(A);
    if (!lu.isInvertible()) continue;
    const Eigen::Matrix<double, 5, 1> x = lu.solve(b);
    if (x[1] * x[1] - 4.0 * x[0] * x[2] >= 0.0) continue;  // not an ellipse
    const Conic c = N.transpose() * conicFromCoefficients(x[0], x[1], x[2], x[3], x[4], 1.0) * N;
    const auto e = ellipseFromConic(c);
    if (!e || !plausible(*e, o)) continue;
    std::vector<int> in = inliersOf(c, points, o.inlier_threshold_px);
    if (in.size() < needed) continue;
    const double cov = coverage(*e, points, in, o.coverage_sectors);
    if (best && score(in.size(), cov) <= score(*best)) continue;

    // Refit on the inliers, then alternate refit and inlier selection while the set grows.
    EllipseDetection d{*e, c, static_cast<int>(in.size()), cov, 0, in};
    for (int round = 0; round < o.refinement_rounds; ++round) {
      std::vector<Eigen::Vector2d> sel;
      sel.reserve(d.inlier_indices.size());
      for (int i : d.inlier_indices) sel.push_back(points[static_cast<size_t>(i)]);
      const auto refit = fitEllipseConic(sel);
      if (!refit) break;
      const auto re = ellipseFromConic(*refit);
      if (!re || !plausible(*re, o)) break;
      std::vector<int> re_in = inliersOf(*refit, points, o.inlier_threshold_px);
      if (re_in.size() < d.inlier_indices.size()) break;
      const double re_cov = coverage(*re, points, re_in, o.coverage_sectors);
      if (score(re_in.size(), re_cov) < score(d)) break;
      const bool same = re_in == d.inlier_indices;
      d = {*re, *refit, static_cast<int>(re_in.size()), re_cov, 0, std::move(re_in)};
      if (same) break;
    }
    best = std::move(d);
    // Adaptive stop: iterations for `confidence` of one all-inlier 5-sample.
    // A hypothesis beats the best only with more inliers than the best's score (its own coverage is
    // at most 1), so that share of inliers is what one clean sample must be drawn from.
    const double w = std::min(1.0, score(*best) / static_cast<double>(n));
    if (best->inliers == static_cast<int>(n) && best->coverage == 1.0) break;
    const double denom = std::log(1.0 - std::pow(w, 5.0));
    // Clamped in double: for a small share the count exceeds any int.
    if (denom < 0.0)
      iteration_budget = static_cast<int>(std::min<double>(o.max_iterations, std::ceil(std::log(1.0 - o.confidence) / denom)));
  }
  if (!best) return best;
  best->iterations = std::min(it + 1, iteration_budget);
  // Final maximum-likelihood step: orthogonal-distance refinement on the inliers, which removes the
  // algebraic fit's bias, then inliers re-selected by true geometric distance.
  for (int round = 0; round < 2; ++round) {
    std::vector<Eigen::Vector2d> sel;
    for (int i : best->inlier_indices) sel.push_back(points[static_cast<size_t>(i)]);
    const Ellipse refined = refineEllipseGeometric(best->ellipse, sel);
    if (!plausible(refined, o)) break;
    std::vector<int> in;
    for (size_t i = 0; i < n; ++i)
      if (geometricDistance(refined, points[i]) < o.inlier_threshold_px) in.push_back(static_cast<int>(i));
    if (in.size() < needed) break;
    best->coverage = coverage(refined, points, in, o.coverage_sectors);
    best->ellipse = refined;
    best->conic = conicFromEllipse(refined);
    best->inliers = static_cast<int>(in.size());
    const bool same = in == best->inlier_indices;
    best->inlier_indices = std::move(in);
    if (same) break;
  }
  return best;
}

}  // namespace leo::detect
