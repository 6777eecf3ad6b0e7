#include "leo/sim/robot/joint_trajectory.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "leo/core/error.h"
#include "leo/core/angle.h"

namespace leo::sim {
namespace {

// Peak speed and acceleration of a rest-to-rest quintic over unit time and unit distance.
constexpr double kQuinticPeakSpeed = 1.875;
constexpr double kQuinticPeakAcceleration = 5.773502691896258;

struct Basis {
  double h0, h1, p1, v1;
};
Basis basis(double s) {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  return {1 - 10 * s3 + 15 * s4 - 6 * s5, s - 6 * s3 + 8 * s4 - 3 * s5, 10 * s3 - 15 * s4 + 6 * s5, -4 * s3 + 7 * s4 - 3 * s5};
}
Basis basisD1(double s) {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s;
  return {-30 * s2 + 60 * s3 - 30 * s4, 1 - 18 * s2 + 32 * s3 - 15 * s4, 30 * s2 - 60 * s3 + 30 * s4, -12 * s2 + 28 * s3 - 15 * s4};
}
Basis basisD2(double s) {
  const double s2 = s * s, s3 = s2 * s;
  return {-60 * s + 180 * s2 - 120 * s3, -36 * s + 96 * s2 - 60 * s3, 60 * s - 180 * s2 + 120 * s3, -24 * s + 84 * s2 - 60 * s3};
}

double restToRestDuration(const Joints& dq, const Ur5eLimits& limits, const TrajectoryTiming& timing) {
  double t = 0.0;
  for (int j = 0; j < 6; ++j) {
    const double d = std::abs(dq[j]);
    t = std::max({t, kQuinticPeakSpeed * d / limits.speed_rad_s, std::sqrt(kQuinticPeakAcceleration * d / limits.acceleration_rad_s2)});
  }
  return std::max(t / timing.speed_fraction, timing.min_segment_s);
}

// Knots: each waypoint, and a second copy after its pause.
struct Knot {
  Joints q;
  double t;
  bool rest;
  const JointWaypoint* from;
};

// Knot velocities: harmonic mean of the neighbouring slopes where they agree in sign (it never
// overshoots a monotone joint, Fritsch–Carlson), zero where a joint turns round or rests.
std::vector<Joints> knotVelocities(const std::vector<Knot>& knots) {
  std::vector<Joints> v(knots.size(), Joints::Zero());
  for (size_t k = 1; k + 1 < knots.size(); ++k) {
    if (knots[k].rest) continue;
    for (int j = 0; j < 6; ++j) {
      const double sa = (knots[k].q[j] - knots[k - 1].q[j]) / (knots[k].t - knots[k - 1].t);
      const double sb = (knots[k + 1].q[j] - knots[k].q[j]) / (knots[k + 1].t - knots[k].t);
      v[k][j] = sa * sb > 0.0 ? 2.0 / (1.0 / sa + 1.0 / sb) : 0.0;
    }
  }
  return v;
}

}  // namespace

void TrajectoryTiming::check() const {
  if (!(speed_fraction > 0.0 && speed_fraction <= 1.0))
    throw OptionError("speed_fraction", "a number in (0, 1]", fmt::format("{}", speed_fraction));
  if (!(min_segment_s > 0.0)) throw OptionError("min_segment_s", "a number > 0", fmt::format("{}", min_segment_s));
}

namespace {

// OptionError naming the waypoint when a joint is past the arm's range.
void checkJointRange(const JointWaypoint& w, const Ur5eLimits& limits) {
  for (int j = 0; j < 6; ++j)
    if (std::abs(w.q[j]) > limits.position_rad + 1e-12)
      throw OptionError(w.label,
                        fmt::format("joint {} ({}) within ±{:.6g} deg", j + 1, Ur5e::jointNames()[static_cast<size_t>(j)],
                                    degreesFromRadians(limits.position_rad)),
                        fmt::format("{:.6g} deg", degreesFromRadians(w.q[j])));
}

}  // namespace

JointTrajectory JointTrajectory::throughSamples(const std::vector<JointWaypoint>& samples, const Ur5eLimits& limits) {
  limits.check();
  if (samples.size() < 2) throw OptionError("samples", "at least two timed samples", std::to_string(samples.size()));
  for (size_t i = 0; i < samples.size(); ++i) {
    const JointWaypoint& w = samples[i];
    if (!w.time_s) throw OptionError(w.label, "a timed sample", "no time");
    if (i > 0 && !(*w.time_s > *samples[i - 1].time_s))
      throw OptionError(w.label, fmt::format("a time after the previous sample's {:.9g} s", *samples[i - 1].time_s),
                        fmt::format("{:.9g} s", *w.time_s));
    checkJointRange(w, limits);
  }
  JointTrajectory traj;
  traj.hold_q_ = samples.front().q;
  traj.hold_time_ = *samples.front().time_s;
  const size_t n = samples.size();
  std::vector<Joints> v(n);
  auto slope = [&](size_t a, size_t b) { return Joints((samples[b].q - samples[a].q) / (*samples[b].time_s - *samples[a].time_s)); };
  v.front() = slope(0, 1), v.back() = slope(n - 2, n - 1);
  for (size_t i = 1; i + 1 < n; ++i) {
    const double h0 = *samples[i].time_s - *samples[i - 1].time_s, h1 = *samples[i + 1].time_s - *samples[i].time_s;
    v[i] = (slope(i - 1, i) * h1 + slope(i, i + 1) * h0) / (h0 + h1);
  }
  for (size_t k = 0; k + 1 < n; ++k)
    traj.segments_.push_back({*samples[k].time_s, *samples[k + 1].time_s, samples[k].q, samples[k + 1].q, v[k], v[k + 1]});
  return traj;
}

JointTrajectory JointTrajectory::fromWaypoints(const std::vector<JointWaypoint>& waypoints, const Ur5eLimits& limits,
                                               const TrajectoryTiming& timing) {
  limits.check();
  timing.check();
  if (waypoints.empty()) throw OptionError("waypoints", "at least one waypoint", "none");
  JointTrajectory traj;
  traj.hold_q_ = waypoints.front().q;
  traj.hold_time_ = waypoints.front().time_s.value_or(0.0);

  std::vector<Knot> knots;
  double t = traj.hold_time_;
  for (size_t i = 0; i < waypoints.size(); ++i) {
    const JointWaypoint& w = waypoints[i];
    if (!(w.pause_s >= 0.0)) throw OptionError(w.label + ".pause_s", "a number >= 0", fmt::format("{}", w.pause_s));
    checkJointRange(w, limits);
    if (i > 0) {
      const double derived = t + restToRestDuration(w.q - knots.back().q, limits, timing);
      if (w.time_s && !(*w.time_s > t))
        throw OptionError(w.label + ".time_s", fmt::format("a time after the previous waypoint's {:.6g} s", t),
                          fmt::format("{:.6g}", *w.time_s));
      t = w.time_s.value_or(derived);
    }
    knots.push_back({w.q, t, i == 0 || i + 1 == waypoints.size() || w.pause_s > 0.0, &w});
    if (w.pause_s > 0.0) {
      t += w.pause_s;
      knots.push_back({w.q, t, true, &w});
    }
  }
  if (knots.size() == 1) return traj;

  const std::vector<Joints> v = knotVelocities(knots);
  for (size_t k = 0; k + 1 < knots.size(); ++k)
    traj.segments_.push_back({knots[k].t, knots[k + 1].t, knots[k].q, knots[k + 1].q, v[k], v[k + 1]});

  // Check the limits densely (the quintic's extrema are not at the knots) and report the worst
  // excess of a segment, so the message gives the peak the user has to bring down.
  for (size_t k = 0; k < traj.segments_.size(); ++k) {
    const Segment& seg = traj.segments_[k];
    constexpr double kWithinLimit = 1.0 + 1e-9;  // of a limit: round-off at a peak that meets it
    struct Excess {
      double ratio = kWithinLimit;
      int joint = -1, kind = 0;
      double value = 0.0, t = 0.0;
    } worst;
    constexpr int kSamples = 64;
    for (int i = 0; i <= kSamples; ++i) {
      const double ts = seg.t0 + (seg.t1 - seg.t0) * i / kSamples;
      const std::array<Joints, 3> values{traj.position(ts), traj.velocity(ts), traj.acceleration(ts)};
      const std::array<double, 3> limit{limits.position_rad, limits.speed_rad_s, limits.acceleration_rad_s2};
      for (int kind = 0; kind < 3; ++kind)
        for (int j = 0; j < 6; ++j) {
          const double ratio = std::abs(values[static_cast<size_t>(kind)][j]) / limit[static_cast<size_t>(kind)];
          if (ratio > worst.ratio) worst = {ratio, j, kind, values[static_cast<size_t>(kind)][j], ts};
        }
    }
    if (worst.joint < 0) continue;
    static const char* const kWhat[] = {"", " speed", " acceleration"};
    static const char* const kUnit[] = {"deg", "deg/s", "deg/s^2"};
    const double limit_value = degreesFromRadians(worst.kind == 0   ? limits.position_rad
                                                  : worst.kind == 1 ? limits.speed_rad_s
                                                                    : limits.acceleration_rad_s2);
    throw OptionError(knots[k + 1].from->label,
                      fmt::format("joint {} ({}){} within {}{:.6g} {} on the way here", worst.joint + 1,
                                  Ur5e::jointNames()[static_cast<size_t>(worst.joint)], kWhat[worst.kind], worst.kind == 0 ? "±" : "",
                                  limit_value, kUnit[worst.kind]),
                      fmt::format("{:.4g} {} at t = {:.4g} s", degreesFromRadians(std::abs(worst.value)), kUnit[worst.kind], worst.t));
  }
  return traj;
}

const JointTrajectory::Segment* JointTrajectory::segmentAt(double t_s, double& s) const {
  if (segments_.empty() || t_s < segments_.front().t0 || t_s > segments_.back().t1) return nullptr;
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t_s, [](double t, const Segment& seg) { return t < seg.t1; });
  if (it == segments_.end()) --it;
  s = (t_s - it->t0) / (it->t1 - it->t0);
  return &*it;
}

Joints JointTrajectory::position(double t_s) const {
  double s = 0.0;
  const Segment* seg = segmentAt(t_s, s);
  if (!seg) {
    if (segments_.empty()) return hold_q_;
    return t_s < startTime() ? segments_.front().q0 : segments_.back().q1;
  }
  const Basis b = basis(s);
  const double T = seg->t1 - seg->t0;
  return b.h0 * seg->q0 + b.p1 * seg->q1 + T * (b.h1 * seg->v0 + b.v1 * seg->v1);
}

Joints JointTrajectory::velocity(double t_s) const {
  double s = 0.0;
  const Segment* seg = segmentAt(t_s, s);
  if (!seg) return Joints::Zero();
  const Basis b = basisD1(s);
  const double T = seg->t1 - seg->t0;
  return (b.h0 * seg->q0 + b.p1 * seg->q1) / T + b.h1 * seg->v0 + b.v1 * seg->v1;
}

Joints JointTrajectory::acceleration(double t_s) const {
  double s = 0.0;
  const Segment* seg = segmentAt(t_s, s);
  if (!seg) return Joints::Zero();
  const Basis b = basisD2(s);
  const double T = seg->t1 - seg->t0;
  return (b.h0 * seg->q0 + b.p1 * seg->q1) / (T * T) + (b.h1 * seg->v0 + b.v1 * seg->v1) / T;
}

std::vector<double> JointTrajectory::knotTimes() const {
  std::vector<double> times;
  if (segments_.empty()) return {hold_time_};
  for (const auto& seg : segments_) times.push_back(seg.t0);
  times.push_back(segments_.back().t1);
  return times;
}

}  // namespace leo::sim
