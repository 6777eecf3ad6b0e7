#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include "leo/core/error.h"
#include "leo/core/image_file.h"
#include "leo/render/frame.h"
#include "temp_dir.h"

namespace leo::render {
namespace {
using leo::testing::TempDir;

TEST(FrameExr, RoundTripsFloat32IncludingGlints) {
  TempDir dir;
  Frame f(7, 5);
  for (size_t i = 0; i < f.luminance.size(); ++i) {
    f.rgb[3 * i] = 1.9e9f * static_cast<float>(i), f.rgb[3 * i + 1] = 0.001f * static_cast<float>(i), f.rgb[3 * i + 2] = 65504.5f;
    f.luminance[i] = 1.5e9f;  // far above half-float's 65504
    f.depth_m[i] = 0.6f + static_cast<float>(i) * 1e-4f;
    f.normal[3 * i + 2] = 1.0f;
    f.object_id[i] = static_cast<std::uint32_t>(i % 4);
    f.motion_px_s[2 * i] = 120.5f * static_cast<float>(i), f.motion_px_s[2 * i + 1] = -3.25f;
  }
  f.masks.emplace_back("ring", std::vector<std::uint8_t>(f.luminance.size(), 0));
  f.masks.back().second[3] = 1;
  const std::string path = (dir.path() / "frame.exr").string();
  writeFrameExr(path, f);
  const Frame g = readFrameExr(path);
  EXPECT_EQ(g.width, 7);
  EXPECT_EQ(g.rgb, f.rgb);
  EXPECT_EQ(g.luminance, f.luminance);
  EXPECT_EQ(g.depth_m, f.depth_m);
  EXPECT_EQ(g.normal, f.normal);
  EXPECT_EQ(g.object_id, f.object_id);
  EXPECT_EQ(g.motion_px_s, f.motion_px_s);
  ASSERT_EQ(g.masks.size(), 1u);
  EXPECT_EQ(g.masks[0].first, "ring");
  EXPECT_EQ(g.masks[0].second, f.masks[0].second);
}

TEST(FrameExr, LuminanceIsAPartOfItsOwn) {
  TempDir dir;
  Frame f(6, 4);
  f.luminance.assign(f.luminance.size(), 42.0f);
  const std::string path = (dir.path() / "frame.exr").string();
  writeFrameExr(path, f);
  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in);
  std::vector<std::string> parts;
  for (int k = 0; in->seek_subimage(k, 0); ++k) parts.push_back(in->spec().get_string_attribute("oiio:subimagename"));
  EXPECT_EQ(parts, (std::vector<std::string>{"rgb", "luminance", "aux"}));
  ASSERT_TRUE(in->seek_subimage(1, 0));
  EXPECT_EQ(in->spec().channelnames, std::vector<std::string>{"Y"});
}

TEST(FrameExr, ReadsTheOlderOnePartLayout) {
  TempDir dir;
  const std::vector<std::string> names{"R",   "G",        "B",        "Y",        "depth.Z", "N.X",      "N.Y",
                                       "N.Z", "objectId", "motion.U", "motion.V", "spp",     "mask.ring"};
  const size_t n = 3 * 2, nc = names.size();
  std::vector<float> pixels(n * nc);
  for (size_t i = 0; i < n; ++i)
    for (size_t c = 0; c < nc; ++c) pixels[i * nc + c] = c == 12 ? static_cast<float>(i % 2) : static_cast<float>(100 * c + i);
  const auto path = dir.path() / "old.exr";
  writeImageAtomically(path, {3, 2, static_cast<int>(nc), PixelType::kFloat, names, true}, pixels.data());
  const Frame g = readFrameExr(path.string());
  EXPECT_EQ(g.rgb[3 * 4 + 1], 104.0f);
  EXPECT_EQ(g.luminance[5], 305.0f);
  EXPECT_EQ(g.object_id[2], 802u);
  EXPECT_EQ(g.motion_px_s[2 * 1 + 1], 1001.0f);
  EXPECT_EQ(g.samples[3], 1103u);
  ASSERT_EQ(g.masks.size(), 1u);
  EXPECT_EQ(g.masks[0].second, (std::vector<std::uint8_t>{0, 1, 0, 1, 0, 1}));
}

TEST(FrameExr, MissingOrCorruptFilesAreInputErrors) {
  TempDir dir;
  EXPECT_THROW(readFrameExr((dir.path() / "none.exr").string()), InputError);
  const auto bad = dir.write("bad.exr", "not an exr at all");
  EXPECT_THROW(readFrameExr(bad.string()), InputError);
  Frame f(16, 16);
  const std::string path = (dir.path() / "t.exr").string();
  writeFrameExr(path, f);
  const std::string bytes = leo::testing::readFile(path);
  const auto cut = dir.write("cut.exr", bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW(readFrameExr(cut.string()), InputError);
}

}  // namespace
}  // namespace leo::render
