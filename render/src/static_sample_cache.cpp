#include "leo/render/static_sample_cache.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "leo/render/scene.h"

namespace leo::render {
namespace {

// Bit for bit: a pose that changed in the last digit may move a hit in the last digit.
bool samePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) { return a.matrix() == b.matrix(); }

Eigen::Vector3d corner(const Eigen::AlignedBox3d& box, int c) { return box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)); }

}  // namespace

StaticSampleCache::Poses StaticSampleCache::posesOf(const SceneInstant& instant) {
  const std::size_t groups = instant.groupCount();
  Poses poses{std::vector<Eigen::Isometry3d>(groups), std::vector<Eigen::Isometry3d>(groups)};
  for (std::size_t g = 0; g < groups; ++g) poses.open[g] = instant.groupPoseOpen(g), poses.close[g] = instant.groupPoseClose(g);
  return poses;
}

void StaticSampleCache::restartAfter(const SceneInstant& previous) {
  have_key_ = false;  // the next key frame clears the pixels, keeping their memory
  last_ = posesOf(previous);
}

void StaticSampleCache::prepare(const SceneInstant& instant, std::size_t pixels) {
  const std::size_t groups = instant.groupCount();
  Poses now = posesOf(instant);

  bool holds = have_key_ && pixels_.size() == pixels && moving_.size() == groups;
  for (std::size_t g = 0; holds && g < groups; ++g)
    holds = moving_[g] ? insideItsBox(instant, g, now) : samePose(now.open[g], key_.open[g]) && samePose(now.close[g], key_.close[g]);
  if (!holds && last_.open.size() == groups) {
    startKeyFrame(instant, now, pixels);
  } else if (!holds) {
    // The first frame: which groups move is not known until the next one, so nothing is kept.
    have_key_ = false;
    pixels_.clear();
  }
  last_ = std::move(now);
}

// The group's vertices lie in its local box; that box's corners, carried to the key frame's box
// frame at the opening and at the closing, must be inside the grown box with room for the slerp's
// arc between the two, which strays from its chord by at most r (1 - cos(θ/2)).
bool StaticSampleCache::insideItsBox(const SceneInstant& instant, std::size_t g, const Poses& now) const {
  const Eigen::AlignedBox3d& local = instant.groupLocalBounds(g);
  if (local.isEmpty()) return true;
  const double angle = Eigen::AngleAxisd(now.open[g].linear().transpose() * now.close[g].linear()).angle();
  double radius = 0.0;
  for (int c = 0; c < 8; ++c) radius = std::max(radius, corner(local, c).norm());
  const double bulge = radius * (1.0 - std::cos(0.5 * angle));
  const Eigen::AlignedBox3d room(boxes_[g].min().array() + bulge, boxes_[g].max().array() - bulge);
  const Eigen::Isometry3d box_from_open = box_from_world_[g] * now.open[g], box_from_close = box_from_world_[g] * now.close[g];
  for (int c = 0; c < 8; ++c)
    if (!room.contains(box_from_open * corner(local, c)) || !room.contains(box_from_close * corner(local, c))) return false;
  return true;
}

void StaticSampleCache::startKeyFrame(const SceneInstant& instant, const Poses& now, std::size_t pixels) {
  const std::size_t groups = now.open.size();
  moving_.assign(groups, 0);
  boxes_.assign(groups, Eigen::AlignedBox3d());
  box_from_world_.assign(groups, Eigen::Isometry3d::Identity());
  for (std::size_t g = 0; g < groups; ++g) {
    const bool moved = !samePose(now.open[g], last_.open[g]) || !samePose(now.close[g], last_.close[g]);
    moving_[g] = static_cast<std::uint8_t>(moved);
    const Eigen::AlignedBox3d& local = instant.groupLocalBounds(g);
    if (!moved || local.isEmpty()) continue;
    // How far a corner moved in the last frame, and the shutter's sweep within this one.
    double step_m = 0.0;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d p = corner(local, c);
      step_m = std::max({step_m, (now.open[g] * p - last_.open[g] * p).norm(), (now.close[g] * p - now.open[g] * p).norm()});
    }
    const double grow = options_.margin_m + options_.frames_ahead * step_m;
    box_from_world_[g] = now.open[g].inverse();
    boxes_[g] = Eigen::AlignedBox3d(local.min().array() - grow, local.max().array() + grow);
  }
  key_ = now;
  pixels_.resize(pixels);
  for (Pixel& p : pixels_) p.values.clear(), p.kept.clear(), p.split.clear();
  have_key_ = true;
  ++key_frames_;
}

void StaticSampleCache::keep(std::size_t pixel, int sample, const PathEstimate& value) {
  if (!have_key_) return;
  Pixel& p = pixels_[pixel];
  const auto s = static_cast<std::size_t>(sample);
  if (p.kept.size() <= s) p.kept.resize(s + 1, 0), p.values.resize(s + 1, Rgb::Zero());
  p.values[s] = value.direct;
  if (value.split) {
    if (p.split.size() <= s) p.split.resize(s + 1);
    p.split[s] = SplitPart{value.incident, value.throughput, value.first_surface};
    p.kept[s] = kKeptSplit;
  } else {
    p.kept[s] = kKept;
  }
}

bool StaticSampleCache::rayAvoidsMovingGroups(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max) const {
  if (!have_key_) return false;
  for (std::size_t g = 0; g < boxes_.size(); ++g) {
    if (!moving_[g] || boxes_[g].isEmpty()) continue;
    // In the box's frame (an isometry: t stays in metres), slabs: the ray's parameter range inside
    // each pair of planes, intersected.
    const Eigen::Vector3d o = box_from_world_[g] * origin, d = box_from_world_[g].linear() * direction;
    double t0 = 0.0, t1 = t_max;
    bool outside = false;
    for (int a = 0; a < 3 && !outside; ++a) {
      const double lo = boxes_[g].min()[a], hi = boxes_[g].max()[a];
      if (d[a] == 0.0) {
        outside = o[a] < lo || o[a] > hi;
        continue;
      }
      double ta = (lo - o[a]) / d[a], tb = (hi - o[a]) / d[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta), t1 = std::min(t1, tb);
      outside = t0 > t1;
    }
    if (!outside) return false;
  }
  return true;
}

}  // namespace leo::render
