#include "leo/sim/bench/augmentation_textures.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "leo/core/image_file.h"
#include "leo/core/rng.h"
#include "leo/render/color.h"

namespace leo::sim {
namespace {

// Each image draws from its own keyed sequence, so adding an image never changes another.
enum Stream : std::uint64_t { kPaint = 1, kTape = 2, kFabric = 3, kFoil = 4, kNoise = 5 };

TextureImage blank(const std::string& name, int n, bool srgb) {
  return {name, n, n, 3, std::vector<float>(static_cast<size_t>(3 * n * n), 0.0f), srgb};
}

void set(TextureImage& t, int x, int y, const Eigen::Vector3d& v) {
  for (int c = 0; c < 3; ++c) t.values[static_cast<size_t>(3 * (y * t.width + x) + c)] = static_cast<float>(std::clamp(v[c], 0.0, 1.0));
}

// Smooth periodic value noise: a lattice of seeded values, bicubically blended, wrapping at `cells`.
class PeriodicNoise {
 public:
  PeriodicNoise(std::uint64_t seed, std::uint64_t stream, int cells) : cells_(cells), values_(static_cast<size_t>(cells * cells)) {
    RandomSequence rng(seed, RngStream::kAssets, 100 + stream, static_cast<std::uint64_t>(cells));
    for (auto& v : values_) v = rng.uniform();
  }
  double at(double u, double v) const {  // u, v in [0, 1)
    const double x = u * cells_, y = v * cells_;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = smooth(x - x0), fy = smooth(y - y0);
    auto lattice = [&](int i, int j) {
      return values_[static_cast<size_t>(((j % cells_ + cells_) % cells_) * cells_ + (i % cells_ + cells_) % cells_)];
    };
    const double a = lattice(x0, y0) + fx * (lattice(x0 + 1, y0) - lattice(x0, y0));
    const double b = lattice(x0, y0 + 1) + fx * (lattice(x0 + 1, y0 + 1) - lattice(x0, y0 + 1));
    return a + fy * (b - a);
  }

 private:
  static double smooth(double t) { return t * t * (3.0 - 2.0 * t); }
  int cells_;
  std::vector<double> values_;
};

// A tangent-space normal map from a periodic height field h(u, v) (in texels), by central differences.
template <class Height>
TextureImage normalMapFrom(const std::string& name, int n, Height&& h) {
  TextureImage t = blank(name, n, false);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double dhdx = 0.5 * (h((x + 1) % n, y) - h((x + n - 1) % n, y));
      const double dhdy = 0.5 * (h(x, (y + 1) % n) - h(x, (y + n - 1) % n));
      // Image y runs down the texture while the normal's +y points up it.
      const Eigen::Vector3d normal = Eigen::Vector3d(-dhdx, dhdy, 1.0).normalized();
      set(t, x, y, 0.5 * (normal + Eigen::Vector3d::Ones()));
    }
  return t;
}

}  // namespace

std::vector<TextureImage> makeAugmentationTextures(std::uint64_t seed, int n) {
  std::vector<TextureImage> out;
  {  // A printed 8 × 8 checkerboard: black ink on white paper.
    TextureImage t = blank("printed_checker", n, true);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) set(t, x, y, Eigen::Vector3d::Constant(((8 * x / n) + (8 * y / n)) % 2 ? 0.04 : 0.82));
    out.push_back(std::move(t));
  }
  {  // White thermal paint with a faint brush and pigment mottling.
    TextureImage t = blank("white_paint", n, true);
    const PeriodicNoise mottle(seed, kPaint, 16);
    RandomSequence grain(seed, RngStream::kAssets, 200 + kPaint);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        set(t, x, y, Eigen::Vector3d::Constant(0.80 + 0.04 * (mottle.at(x / double(n), y / double(n)) - 0.5) + 0.01 * grain.normal()));
    out.push_back(std::move(t));
  }
  {  // Kapton tape: amber strips 1/6 of the panel wide with dark seams where they overlap.
    TextureImage t = blank("kapton_tape", n, true);
    const PeriodicNoise shade(seed, kTape, 8);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const double strip = std::fmod(6.0 * y / n, 1.0);
        const double seam = strip < 0.04 ? 0.55 : 1.0;
        const double s = seam * (0.95 + 0.1 * shade.at(x / double(n), y / double(n)));
        set(t, x, y, s * Eigen::Vector3d(0.62, 0.34, 0.08));
      }
    out.push_back(std::move(t));
  }
  {  // Beta cloth: a plain weave, threads 1/32 of the panel, as albedo and as relief.
    const int threads = 32;
    auto weave = [&](int x, int y) {
      const double u = threads * static_cast<double>(x) / n, v = threads * static_cast<double>(y) / n;
      const int over = (static_cast<int>(u) + static_cast<int>(v)) % 2;
      const double along = over ? std::sin(M_PI * std::fmod(v, 1.0)) : std::sin(M_PI * std::fmod(u, 1.0));
      return along;  // 0 at a thread's edge, 1 on its crown
    };
    TextureImage t = blank("fabric", n, true);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) set(t, x, y, Eigen::Vector3d::Constant(0.55 + 0.2 * weave(x, y)));
    out.push_back(std::move(t));
    out.push_back(normalMapFrom("fabric_normal", n, [&](int x, int y) { return 1.5 * weave(x, y); }));
  }
  {  // Crinkled gold foil: seeded straight folds (as the Mylar), as a normal map for a gold conductor.
    struct Fold {
      double px, py, nx, ny, width, height;
    };
    std::vector<Fold> folds;
    for (int k = 0; k < 30; ++k) {
      RandomSequence rng(seed, RngStream::kAssets, 200 + kFoil, static_cast<std::uint64_t>(k));
      const double a = rng.uniform(0.0, M_PI);
      folds.push_back({rng.uniform(0.0, n), rng.uniform(0.0, n), std::cos(a), std::sin(a), rng.uniform(3.0, 20.0), rng.uniform(-3.0, 3.0)});
    }
    out.push_back(normalMapFrom("gold_foil_normal", n, [&](int x, int y) {
      double h = 0.0;
      for (const Fold& f : folds)
        for (int dy = -1; dy <= 1; ++dy)  // the nearest periodic copy of every fold, so the map tiles
          for (int dx = -1; dx <= 1; ++dx) {
            const double d = std::abs((x - f.px + dx * n) * f.nx + (y - f.py + dy * n) * f.ny);
            h += f.height * std::max(0.0, 1.0 - d / f.width);
          }
      return h;
    }));
  }
  {  // Random grey fractal noise: a pattern with no structure the detector could learn.
    TextureImage t = blank("noise", n, true);
    const PeriodicNoise a(seed, kNoise, 4), b(seed, kNoise + 10, 16), c(seed, kNoise + 20, 64);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const double u = x / double(n), v = y / double(n);
        set(t, x, y, Eigen::Vector3d::Constant(0.1 + 0.5 * (0.5 * a.at(u, v) + 0.3 * b.at(u, v) + 0.2 * c.at(u, v))));
      }
    out.push_back(std::move(t));
  }
  return out;
}

void writeTexturePng(const std::filesystem::path& path, const TextureImage& t) {
  std::vector<unsigned char> bytes(t.values.size());
  for (size_t i = 0; i < bytes.size(); ++i) {
    const double v = std::clamp(static_cast<double>(t.values[i]), 0.0, 1.0);
    const double e = t.srgb ? render::linearToSrgb(v) : v;
    bytes[i] = static_cast<unsigned char>(std::lround(255.0 * e));
  }
  writeImageAtomically(path, {t.width, t.height, t.channels, PixelType::kUint8, {}, false}, bytes.data());
}

}  // namespace leo::sim
