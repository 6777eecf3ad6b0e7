#pragma once
// The samples of a frame that the next frame would trace again to the same value, kept.
//
// The camera never moves, and most of the bench does not: a sample whose path (every ray it traced,
// shadow rays included) keeps clear of the groups that move comes out bit for bit the same in the
// next frame, as long as the groups that were still have not moved and the moving ones are still
// inside the boxes its rays were tested against. Samples are keyed by (seed, pixel, sample), so the
// renderer only has to trace the others, and a frame rendered with the cache is the frame rendered
// without it (tests/render/static_sample_cache_test.cpp shows it, frame after frame).
//
// A key frame starts over: the groups that moved since the frame before are the moving ones, each
// given a box in its own frame around its vertices, where it is now, grown by `margin_m` plus the
// distance it moved in that frame times `frames_ahead` (the further it moves a frame, the sooner it
// would leave a tight box). Boxes in the groups' frames, not the world's: a robot link's world box,
// turned with it, holds much more than the link. The cached samples stay valid while every moving
// group stays inside its box, the shutter's motion included, and no still one moves. The decisions
// depend on the poses alone: the same for any thread count. Which frames were key frames is part of
// what a frame is (restartAfter says why): a renderer that stops and goes on restarts the cache.
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "leo/render/color.h"
#include "leo/render/path_estimate.h"

namespace leo::render {

class SceneInstant;

struct StaticSampleCacheOptions {
  double margin_m = 0.005;
  double frames_ahead = 8.0;
};

class StaticSampleCache {
 public:
  explicit StaticSampleCache(StaticSampleCacheOptions options = {}) : options_(options) {}

  // Before a frame of `pixels` pixels at this instant: keeps what is cached if it still holds there,
  // else starts a key frame.
  void prepare(const SceneInstant& instant, std::size_t pixels);

  // Forgets every kept sample, so that the next frame is a key frame after `previous` (the instant
  // of the frame rendered before it). A kept sample is the traced one, bit for bit, but the samples
  // traced beside it share Embree packets with other companions than without the cache, and a ray's
  // result in a packet can differ in its last bit with its companions (embree/ray_packets.h): a
  // frame depends on the key frames before it. A run restarts its cache at every checkpoint, so
  // that a run resumed there, whose cache is new, renders the uninterrupted run's frames.
  void restartAfter(const SceneInstant& previous);

  // Whether sample `sample` of pixel `pixel` is kept, and then its value.
  bool find(std::size_t pixel, int sample, PathEstimate& value) const {
    if (!have_key_) return false;
    const Pixel& p = pixels_[pixel];
    const auto s = static_cast<std::size_t>(sample);
    if (s >= p.kept.size() || !p.kept[s]) return false;
    value = PathEstimate{};
    value.direct = p.values[s];
    if (p.kept[s] == kKeptSplit) {
      const SplitPart& part = p.split[s];
      value.incident = part.incident, value.throughput = part.throughput, value.first_surface = part.first_surface, value.split = true;
    }
    return true;
  }
  // Keeps a sample whose rays missed every box (avoidsMovingGroups). Each pixel is written by one
  // thread at a time.
  void keep(std::size_t pixel, int sample, const PathEstimate& value);

  // Whether a ray from `origin` along unit `direction` up to t_max (m; may be infinite) stays clear
  // of every moving group's box, and whether a hit on this group is on a still one.
  bool rayAvoidsMovingGroups(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max) const;
  bool groupIsStill(int group) const {
    return group >= 0 && static_cast<std::size_t>(group) < moving_.size() && !moving_[static_cast<std::size_t>(group)];
  }

  // Key frames started since construction.
  std::uint64_t keyFrames() const { return key_frames_; }

 private:
  // A split sample's other parts (path_estimate.h), stored only where the diffuse filter asks for
  // them: the cache of an unsplit render stays 24 bytes a sample.
  struct SplitPart {
    Rgb incident, throughput;
    std::int64_t first_surface = -1;
  };
  static constexpr std::uint8_t kKept = 1, kKeptSplit = 2;
  struct Pixel {
    std::vector<Rgb> values;         // PathEstimate::direct
    std::vector<std::uint8_t> kept;  // 0, kKept or kKeptSplit
    std::vector<SplitPart> split;    // sized with the first split sample kept
  };
  struct Poses {  // every group's, at the shutter's opening and closing
    std::vector<Eigen::Isometry3d> open, close;
  };
  static Poses posesOf(const SceneInstant& instant);
  void startKeyFrame(const SceneInstant& instant, const Poses& now, std::size_t pixels);
  bool insideItsBox(const SceneInstant& instant, std::size_t group, const Poses& now) const;

  StaticSampleCacheOptions options_;
  std::vector<Pixel> pixels_;
  std::vector<std::uint8_t> moving_;  // per group, at the key frame
  // Per moving group: its frame at the key frame (group_from_world) and its grown box there.
  std::vector<Eigen::Isometry3d> box_from_world_;
  std::vector<Eigen::AlignedBox3d> boxes_;
  Poses key_;   // at the key frame
  Poses last_;  // the frame before: which groups move, and how far a frame
  bool have_key_ = false;
  std::uint64_t key_frames_ = 0;
};

}  // namespace leo::render
