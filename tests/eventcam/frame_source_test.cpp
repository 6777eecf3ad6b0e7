// Every frame source `leosim events` reads, on data made here: a run's three-part EXR frames, EXR
// with other channels, 16-bit and 8-bit PNG, folders without an index, MP4 and AVI videos.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "leo/core/error.h"
#include "leo/core/image_file.h"
#include "leo/core/srgb.h"
#include "leo/eventcam/io/frame_sequence.h"
#include "leo/eventcam/io/frame_source.h"
#include "leo/eventcam/io/media_codecs.h"
#include "leo/core/time.h"
#include "option_error.h"
#include "temp_dir.h"

namespace leo::eventcam {
namespace {
using leo::testing::TempDir;

// PNG and video need the media codecs (media_codecs.h); EXR is read without them.
[[maybe_unused]] const bool kMediaCodecs = (useMediaCodecs(), true);

constexpr int kW = 6, kH = 4;
constexpr size_t kN = kW * kH;

FrameSourceOptions sensor() {
  FrameSourceOptions o;
  o.width = kW, o.height = kH;
  return o;
}

// Every frame of the source, decoded, with its time.
std::vector<std::pair<double, DecodedFrame>> readAll(FrameSource& source) {
  std::vector<std::pair<double, DecodedFrame>> frames;
  while (auto f = source.next()) frames.emplace_back(f->t_s, f->decode());
  return frames;
}

TEST(FrameIndex, RoundTripsTimesToTheNanosecond) {
  TempDir dir;
  const std::vector<FrameEntry> written{{"000000.exr", 0.0}, {"000001.exr", 0.1 + 0.2}, {"000002.exr", 1.0 / 3.0}};
  writeFrameIndex(dir.path(), written);
  const auto read = readFrameIndex(dir.path());
  ASSERT_EQ(read.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(read[k].file, dir.path() / written[k].file);
    EXPECT_EQ(std::llround(read[k].t_s * leo::kNsPerSecond), std::llround(written[k].t_s * leo::kNsPerSecond));
  }
  EXPECT_EQ(leo::testing::readFile(dir.path() / "timestamps.csv"), "file,t_s\n000000.exr,0\n000001.exr,0.3\n000002.exr,0.333333333\n");
}

TEST(FrameSource, ReadsAThreePartFrameByItsLuminancePart) {
  TempDir dir;
  std::vector<FrameEntry> index;
  for (int k = 0; k < 3; ++k) {
    std::vector<float> rgb(3 * kN, 1.0f), y(kN), aux(2 * kN, 7.0f);
    for (size_t i = 0; i < kN; ++i) y[i] = static_cast<float>(1e6 * (k + 1) + static_cast<double>(i));  // glint-bright: float, not half
    const std::string name = "00000" + std::to_string(k) + ".exr";
    writeImagePartsAtomically(dir.path() / name, {{"rgb", {kW, kH, 3, PixelType::kFloat, {"R", "G", "B"}, true}, rgb.data()},
                                                  {"luminance", {kW, kH, 1, PixelType::kFloat, {"Y"}, true}, y.data()},
                                                  {"aux", {kW, kH, 2, PixelType::kFloat, {"depth.Z", "objectId"}, true}, aux.data()}});
    index.push_back({name, 0.001 * k});
  }
  writeFrameIndex(dir.path(), index);
  FrameSourceOptions o = sensor();
  o.slowmotion_factor = 2.0;
  const auto source = openFrameSource(dir.path(), o);
  EXPECT_EQ(source->expectedFrames(), 3u);
  const auto frames = readAll(*source);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[2].first, 0.001 * 2 / 2.0);
  EXPECT_EQ(frames[2].second.luminance_cd_m2[5], 3e6f + 5.0f);  // Y itself, not R G B
  EXPECT_TRUE(frames[2].second.rgb.empty());
}

TEST(FrameSource, ExrWithoutYGivesLuminanceFromRgbOrTheNamedChannel) {
  TempDir dir;
  const size_t nc = 4;
  std::vector<float> px(kN * nc);
  for (size_t i = 0; i < kN; ++i) px[i * nc] = 10.0f, px[i * nc + 1] = 20.0f, px[i * nc + 2] = 40.0f, px[i * nc + 3] = 5.0f;
  const auto file = dir.path() / "a.exr";
  writeImageAtomically(file, {kW, kH, 4, PixelType::kFloat, {"R", "G", "B", "L"}, true}, px.data());
  FrameSourceOptions o = sensor();
  o.colour = true;
  const DecodedFrame rgb = decodeImageFile(file, o);
  EXPECT_NEAR(rgb.luminance_cd_m2[3], 0.2126 * 10 + 0.7152 * 20 + 0.0722 * 40, 1e-4);
  EXPECT_EQ(rgb.rgb[3 * 3 + 2], 40.0f);
  o.channel = "L";
  EXPECT_EQ(decodeImageFile(file, o).luminance_cd_m2[7], 5.0f);
  o.channel = "Z";
  EXPECT_EQ(leo::testing::inputErrorOf([&] { decodeImageFile(file, o); }),
            file.string() + ": no channel 'Z' (it has: B G L R)");  // OpenEXR keeps channels in name order
}

TEST(FrameSource, SixteenBitCountsAreLinear) {
  TempDir dir;
  std::vector<std::uint16_t> px(kN, 1000);
  px[2] = 65535;
  writeImageAtomically(dir.path() / "a.png", {kW, kH, 1, PixelType::kUint16, {}, false}, px.data());
  FrameSourceOptions o = sensor();
  o.cd_m2_per_count = 0.5;
  const DecodedFrame f = decodeImageFile(dir.path() / "a.png", o);
  EXPECT_NEAR(f.luminance_cd_m2[0], 500.0f, 1e-3);
  EXPECT_NEAR(f.luminance_cd_m2[2], 32767.5f, 1e-2);
}

TEST(FrameSource, EightBitCodesAreSrgbDecodedUnlessLinear) {
  TempDir dir;
  std::vector<std::uint8_t> px(kN * 3, 128);  // grey RGB
  writeImageAtomically(dir.path() / "a.png", {kW, kH, 3, PixelType::kUint8, {}, false}, px.data());
  FrameSourceOptions o = sensor();
  o.cd_m2_per_count = 2.0;
  EXPECT_NEAR(decodeImageFile(dir.path() / "a.png", o).luminance_cd_m2[4], 2.0 * 255.0 * srgbToLinear(128.0 / 255.0),
              1e-3);  // 109.9, not 256
  o.linear = true;
  EXPECT_NEAR(decodeImageFile(dir.path() / "a.png", o).luminance_cd_m2[4], 256.0, 1e-3);
}

TEST(FrameSource, FolderWithoutIndexNeedsFps) {
  TempDir dir;
  std::vector<std::uint8_t> px(kN, 50);
  for (const char* name : {"b.png", "a.png", "c.png"})
    writeImageAtomically(dir.path() / name, {kW, kH, 1, PixelType::kUint8, {}, false}, px.data());
  dir.write("notes.txt", "not a frame");
  EXPECT_EQ(leo::testing::inputErrorOf([&] { openFrameSource(dir.path(), sensor()); }),
            dir.path().string() + ": no timestamps.csv ('file,t_s' rows) in this folder; pass --fps to space its images evenly");
  FrameSourceOptions o = sensor();
  o.fps = 50.0;
  const auto source = openFrameSource(dir.path(), o);
  std::vector<std::string> names;
  std::vector<double> times;
  while (auto f = source->next()) names.push_back(std::filesystem::path(f->name).filename().string()), times.push_back(f->t_s);
  EXPECT_EQ(names, (std::vector<std::string>{"a.png", "b.png", "c.png"}));
  EXPECT_EQ(times, (std::vector<double>{0.0, 0.02, 0.04}));
}

TEST(FrameSource, OtherSizesAreRejectedOrResized) {
  TempDir dir;
  std::vector<float> px(4 * kW * 2 * kH, 8.0f);
  for (int x = 0; x < 2 * kW; ++x) px[static_cast<size_t>(x)] = 0.0f;  // top row dark: area averaging halves it
  const auto file = dir.path() / "big.exr";
  writeImageAtomically(file, {2 * kW, 2 * kH, 1, PixelType::kFloat, {"Y"}, true}, px.data());
  EXPECT_EQ(leo::testing::inputErrorOf([&] { decodeImageFile(file, sensor()); }),
            file.string() + ": frame is 12 x 8, the sensor 6 x 4 (pass --resize to scale frames to the sensor, as v2e does)");
  FrameSourceOptions o = sensor();
  o.resize = true;
  const DecodedFrame f = decodeImageFile(file, o);
  ASSERT_EQ(f.luminance_cd_m2.size(), kN);
  EXPECT_FLOAT_EQ(f.luminance_cd_m2[0], 4.0f);
  EXPECT_FLOAT_EQ(f.luminance_cd_m2[kW], 8.0f);
}

// A grey video whose level steps up each frame, through OpenCV's writer.
void writeVideo(const std::filesystem::path& file, int fourcc, double fps) {
  cv::VideoWriter writer(file.string(), fourcc, fps, cv::Size(16, 16));
  ASSERT_TRUE(writer.isOpened()) << file;
  for (int k = 0; k < 6; ++k) writer.write(cv::Mat(16, 16, CV_8UC3, cv::Scalar::all(60 + 30 * k)));
}

void expectGreyRamp(const std::filesystem::path& file, double fps) {
  FrameSourceOptions o;
  o.width = o.height = 16;
  const auto source = openFrameSource(file, o);
  const auto frames = readAll(*source);
  ASSERT_EQ(frames.size(), 6u) << file;
  for (size_t k = 0; k < frames.size(); ++k) {
    EXPECT_NEAR(frames[k].first, static_cast<double>(k) / fps, 1e-6) << file << " frame " << k;  // the container's times
    const double code = 60.0 + 30.0 * static_cast<double>(k);
    // Lossy codecs: within 3 codes of the grey written.
    const double lo = 255.0 * srgbToLinear((code - 3) / 255.0), hi = 255.0 * srgbToLinear((code + 3) / 255.0);
    EXPECT_GE(frames[k].second.luminance_cd_m2[8 * 16 + 8], lo) << file << " frame " << k;
    EXPECT_LE(frames[k].second.luminance_cd_m2[8 * 16 + 8], hi) << file << " frame " << k;
  }
}

TEST(FrameSource, ReadsMp4AndAviVideos) {
  TempDir dir;
  writeVideo(dir.path() / "a.mp4", cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 25.0);
  writeVideo(dir.path() / "a.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 20.0);
  expectGreyRamp(dir.path() / "a.mp4", 25.0);
  expectGreyRamp(dir.path() / "a.avi", 20.0);
  // --fps and the slow-motion factor replace the container's times.
  FrameSourceOptions o;
  o.width = o.height = 16;
  o.fps = 1000.0;
  o.slowmotion_factor = 10.0;
  const auto source = openFrameSource(dir.path() / "a.avi", o);
  source->next();
  EXPECT_NEAR(source->next()->t_s, 1e-4, 1e-12);
}

TEST(FrameSource, UnreadableInputsNameThePath) {
  TempDir dir;
  const auto junk = dir.write("junk.mp4", "not a video");
  EXPECT_NE(leo::testing::inputErrorOf([&] { openFrameSource(junk, sensor()); }).find(junk.string() + ": cannot open the video"),
            std::string::npos);
  const auto text = dir.write("frames.txt", "x");
  EXPECT_EQ(leo::testing::inputErrorOf([&] { openFrameSource(text, sensor()); }),
            text.string() +
                ": expected a folder of frames, a video (.mp4 .avi .mov .mkv .webm .m4v .mpg) or a ROS bag (.bag), got a '.txt' file");
  EXPECT_EQ(leo::testing::inputErrorOf([&] { openFrameSource(dir.path() / "none", sensor()); }),
            (dir.path() / "none").string() + ": no such folder or video file");
  const auto bad_png = dir.write("f/a.png", "not a png");
  dir.write("f/timestamps.csv", "file,t_s\na.png,0\na.png,1\n");
  const auto source = openFrameSource(dir.path() / "f", sensor());
  EXPECT_NE(leo::testing::inputErrorOf([&] { source->next()->decode(); }).find(bad_png.string() + ": cannot read image"),
            std::string::npos);
  const auto bad_exr = dir.write("g/a.exr", "not an exr");
  EXPECT_EQ(leo::testing::inputErrorOf([&] { decodeImageFile(bad_exr, sensor()); }).rfind(bad_exr.string() + ": cannot read EXR: ", 0), 0u);
  FrameSourceOptions o = sensor();
  o.slowmotion_factor = 0.0;
  EXPECT_EQ(leo::testing::inputErrorOf([&] { openFrameSource(dir.path() / "f", o); }),
            "key 'slowmotion_factor': expected a number > 0, got 0");
}

}  // namespace
}  // namespace leo::eventcam
