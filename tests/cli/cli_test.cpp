// The CLI's contract: exit 0 on success, 2 with one line on bad input, --help everywhere.
#include <gtest/gtest.h>

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "leo/core/atomic_file.h"
#include "leo/core/image_file.h"
#include "leo/render/frame.h"
#include "leosim_cli.h"
#include "temp_dir.h"

namespace {
using leo::testing::TempDir;

using Result = leo::testing::CliResult;
Result run(const std::string& args) { return leo::testing::runLeosim(args); }

const std::string kSource = LEOSIM_SOURCE_DIR;

TEST(Cli, VersionNamesGitHashAndDependencies) {
  const Result r = run("--version");
  EXPECT_EQ(r.rc, 0);
  EXPECT_EQ(r.output.rfind("leosim 0.", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("git "), std::string::npos);
  EXPECT_NE(r.output.find("Eigen3 3."), std::string::npos);
  EXPECT_NE(r.output.find("OpenCV 4."), std::string::npos);
}

TEST(Cli, HelpOnEveryLevel) {
  for (const char* args : {"--help", "check --help", "truth --help", "render --help", "run --help"}) {
    const Result r = run(args);
    EXPECT_EQ(r.rc, 0) << args;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << args;
  }
}

// The help shows each option's default from the variable it sets, which the option structs
// initialise; the texts repeat none by hand (a repeated default goes stale when the struct changes).
TEST(Cli, HelpShowsTheDefaultsTheOptionsHold) {
  const Result study = run("study convergence --help");
  EXPECT_EQ(study.rc, 0);
  for (const char* shown : {"--start-s FLOAT=0.5", "--end-s FLOAT=0.7", "--rate-hz FLOAT=400", "--reference-spp INT=256"})
    EXPECT_NE(study.output.find(shown), std::string::npos) << shown << "\n" << study.output;
  const Result train = run("train --help");
  EXPECT_NE(train.output.find("--epochs INT=10"), std::string::npos) << train.output;
  for (const char* args :
       {"--help", "run --help", "render --help", "events --help", "detect --help", "train --help", "study lighting --help",
        "study convergence --help", "dataset --help", "benchmark --help", "assets --help", "truth --help"}) {
    const Result r = run(args);
    EXPECT_EQ(r.output.find("(default "), std::string::npos) << args << "\n" << r.output;
  }
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("").rc, 2);
  EXPECT_EQ(run("frobnicate").rc, 2);
  EXPECT_EQ(run("truth").rc, 2);  // missing SCENARIO
}

TEST(Cli, CheckAcceptsShippedScenario) {
  const Result r = run("check " + kSource + "/configs/scenarios/default.yaml");
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find(": ok (scenario 'default', trajectory approach"), std::string::npos) << r.output;
}

TEST(Cli, BadConfigIsOneLineAndExitTwo) {
  TempDir dir;
  const auto f = dir.write("bad.yaml", "camera:\n  f_number: -5\n");
  const Result r = run("check " + f.string());
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.output, "leosim: error: " + f.string() + ":2:13: key 'camera.f_number': expected a number in [0.5, 64], got -5\n");
}

TEST(Cli, BadFlagValueIsOneLineAndExitTwo) {
  TempDir dir;
  const Result r = run("truth " + kSource + "/configs/scenarios/default.yaml --out " + dir.path().string() + " --times 1:0:0.1");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.output, "leosim: error: --times: expected START:STOP:STEP with STOP >= START and STEP > 0, got '1:0:0.1'\n");
}

TEST(Cli, TruthWritesLabelsMasksAndManifest) {
  TempDir dir;
  const Result r = run("truth " + kSource + "/configs/scenarios/default.yaml --out " + dir.path().string() + " --times 0,4,8 --masks");
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "labels.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "masks/ring_000002.png"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "masks/markers_000000.png"));
  const std::string manifest = leo::testing::readFile(dir.path() / "manifest.json");
  EXPECT_NE(manifest.find("\"git_hash\""), std::string::npos);
  EXPECT_NE(manifest.find("\"finished_utc\": \"20"), std::string::npos);
  EXPECT_NE(manifest.find("\"from_range_m\": 1.0"), std::string::npos);  // config as resolved
}

TEST(Cli, RenderWritesAFloatExrAndPreview) {
  TempDir dir;
  const auto exr = dir.path() / "f.exr";
  const Result r = run("render " + kSource + "/configs/scenarios/default.yaml --time 2 --spp 1 --out " + exr.string() + " --preview " +
                       (dir.path() / "f.png").string());
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(exr));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "f.png"));
  const Result bad = run("render " + kSource + "/configs/scenarios/default.yaml --spp 0 --out " + exr.string());
  EXPECT_EQ(bad.rc, 2);
  EXPECT_EQ(bad.output, "leosim: error: --spp: expected an integer in 1..1048576, got 0\n");
  const auto blurred = dir.path() / "blur.exr";
  const Result shutter =
      run("render " + kSource + "/configs/scenarios/default.yaml --time 2 --spp 1 --shutter-s 0.02 --out " + blurred.string());
  ASSERT_EQ(shutter.rc, 0) << shutter.output;
  EXPECT_TRUE(std::filesystem::exists(blurred));
  const Result bad_shutter = run("render " + kSource + "/configs/scenarios/default.yaml --shutter-s -1 --out " + blurred.string());
  EXPECT_EQ(bad_shutter.rc, 2);
  EXPECT_EQ(bad_shutter.output, "leosim: error: --shutter-s: expected a duration in [0, 10] s, got -1\n");
}

TEST(Cli, RenderTakesTheScenariosQualityUnlessAFlagSetsIt) {
  // The frame a run would make: the scenario's adaptive sampler, then a fixed count from --spp.
  TempDir dir;
  const auto scenario = dir.write("adaptive.yaml", "extends: [" + kSource + "/configs/scenarios/default.yaml, " + kSource +
                                                       "/configs/presets/quality/legacy_4spp.yaml]\n" +
                                                       "run: {max_depth: 2, adaptive_sampling: {enabled: true, min_samples_per_pixel: 2, "
                                                       "max_samples_per_pixel: 4, target_log_error: 10}}\n");
  const auto exr = dir.path() / "f.exr";
  const Result adaptive = run("render " + scenario.string() + " --time 2 --out " + exr.string());
  ASSERT_EQ(adaptive.rc, 0) << adaptive.output;
  EXPECT_NE(adaptive.output.find(", 2.0 spp,"), std::string::npos) << adaptive.output;  // a loose target stops every pixel at the minimum
  const Result fixed = run("render " + scenario.string() + " --time 2 --spp 3 --out " + exr.string());
  ASSERT_EQ(fixed.rc, 0) << fixed.output;
  EXPECT_NE(fixed.output.find(", 3.0 spp,"), std::string::npos) << fixed.output;
}

TEST(Cli, RunWritesEventsLabelsSummaryAndManifest) {
  TempDir dir;
  const auto scenario =
      dir.write("short.yaml", "extends: [" + kSource + "/configs/scenarios/default.yaml, " + kSource +
                                  "/configs/presets/quality/legacy_4spp.yaml]\n" +
                                  "run: {end_s: 0.02, time_sampling: fixed, render_rate_hz: 100, samples_per_pixel: 1, max_depth: 2}\n");
  const Result r = run("run " + scenario.string() + " --out " + (dir.path() / "out").string());
  ASSERT_EQ(r.rc, 0) << r.output;
  for (const char* f : {"events.h5", "labels.csv", "summary.json", "manifest.json", "detections.csv", "saturation.csv", "aps/000000.png",
                        "aps/000000.exr", "plots/saturation.png", "plots/detection.png", "plots/centre_error.png"})
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out/.resume"));
  const std::string summary = leo::testing::readFile(dir.path() / "out/summary.json");
  // 0, 10 and 20 ms at the fixed rate, and the end of the APS exposure that starts at 0 (0.5 ms).
  EXPECT_NE(summary.find("\"frames\": 4"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"rgb_roi_percent\""), std::string::npos) << summary;
  const auto bad = dir.write("bad.yaml", "extends: " + kSource + "/configs/scenarios/default.yaml\nrun: {render_rate_hz: 0}\n");
  const Result b = run("run " + bad.string() + " --out " + (dir.path() / "out2").string());
  EXPECT_EQ(b.rc, 2);
  EXPECT_EQ(b.output, "leosim: error: " + bad.string() + ":2:23: key 'run.render_rate_hz': expected a number in (0, 1e6], got 0\n");
  const std::string out = (dir.path() / "out").string();
  const Result traced = run("detect --events " + out + "/events.h5 --scenario " + scenario.string() + " --out " + out +
                            "/again.csv --trace-dir " + out + "/trace --labels " + out + "/labels.csv");
  EXPECT_EQ(traced.rc, 0) << traced.output;
  const Result no_dir = run("detect --events " + out + "/events.h5 --scenario " + scenario.string() + " --out " + out +
                            "/again.csv --labels " + out + "/labels.csv");
  EXPECT_EQ(no_dir.rc, 2);
  EXPECT_EQ(no_dir.output, "leosim: error: --labels: only used with --trace-dir\n");
}

TEST(Cli, EventsFromARunsOwnFramesEqualTheRunsEvents) {
  TempDir dir;
  const auto scenario =
      dir.write("frames.yaml",
                "extends: [" + kSource + "/configs/scenarios/default.yaml, " + kSource + "/configs/presets/quality/legacy_4spp.yaml]\n" +
                    "run: {start_s: 2, end_s: 2.03, time_sampling: fixed, render_rate_hz: 200, samples_per_pixel: 1, max_depth: 2,\n"
                    "      write_frames: true, event_formats: [txt]}\n");
  const std::string out = (dir.path() / "out").string();
  const Result r = run("run " + scenario.string() + " --out " + out);
  ASSERT_EQ(r.rc, 0) << r.output;
  const std::string index = leo::testing::readFile(dir.path() / "out/frames/timestamps.csv");
  EXPECT_EQ(index.rfind("file,t_s\n000000.exr,2\n000001.exr,2.0005\n000002.exr,2.005\n", 0), 0u) << index;
  // The same lens and sensor on the same frames: the same events, to the nanosecond.
  const Result e = run("events --frames " + out + "/frames --sensor " + scenario.string() + " --out " + out + "/again.txt --threads 1");
  ASSERT_EQ(e.rc, 0) << e.output;
  EXPECT_EQ(leo::testing::readFile(dir.path() / "out/again.txt"), leo::testing::readFile(dir.path() / "out/events.txt"));
  const Result noisy =
      run("events -i " + out + "/frames --sensor " + scenario.string() + " --preset v2e-noisy --out " + out + "/noisy.txt");
  ASSERT_EQ(noisy.rc, 0) << noisy.output;
  EXPECT_NE(leo::testing::readFile(dir.path() / "out/noisy.txt"), leo::testing::readFile(dir.path() / "out/events.txt"));
  const Result bad_preset = run("events -i " + out + "/frames --sensor " + scenario.string() + " --preset loud --out " + out + "/x.txt");
  EXPECT_EQ(bad_preset.rc, 2);
  EXPECT_NE(bad_preset.output.find("--preset: loud not in {v2e-clean,v2e-noisy}"), std::string::npos) << bad_preset.output;
  const Result bad_fps =
      run("events -i " + out + "/frames --sensor " + scenario.string() + " --input-slowmotion-factor -1 --out " + out + "/x.txt");
  EXPECT_EQ(bad_fps.rc, 2);
  EXPECT_EQ(bad_fps.output, "leosim: error: --input-slowmotion-factor: expected a number > 0, got -1\n");
  const Result old_flag =
      run("events -i " + out + "/frames --sensor " + scenario.string() + " --png-cd-m2-per-count 2 --out " + out + "/old.txt");
  EXPECT_EQ(old_flag.rc, 0) << old_flag.output;
  EXPECT_NE(old_flag.output.find("--png-cd-m2-per-count is now --cd-m2-per-count"), std::string::npos) << old_flag.output;
}

TEST(Cli, EventsFromPngsAndTheFrontStaysLean) {
  // `leosim` runs `events` on EXR frames itself and hands images and videos to leosim-full: the same
  // command line either way.
  TempDir dir;
  const auto sensor =
      dir.write("sensor.yaml", "camera: {width_px: 8, height_px: 6}\nsensor: {dvs: {shot_noise_rate_hz: 0, leak_rate_hz: 0}}\n");
  for (int i = 0; i < 4; ++i) {
    std::vector<std::uint8_t> px(8 * 6, static_cast<std::uint8_t>(40 + 50 * i));
    leo::writeImageAtomically(dir.path() / "pngs" / ("f" + std::to_string(i) + ".png"), {8, 6, 1, leo::PixelType::kUint8, {}, false},
                              px.data());
  }
  const Result r = run("events -i " + (dir.path() / "pngs").string() + " --fps 100 --sensor " + sensor.string() + " --out " +
                       (dir.path() / "e.txt").string());
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("4 images in " + (dir.path() / "pngs").string() + " at 100 frames/s over 0.03 s"), std::string::npos) << r.output;
  const Result no_fps =
      run("events -i " + (dir.path() / "pngs").string() + " --sensor " + sensor.string() + " --out " + (dir.path() / "e.txt").string());
  EXPECT_EQ(no_fps.rc, 2);
  EXPECT_EQ(no_fps.output, "leosim: error: " + (dir.path() / "pngs").string() +
                               ": no timestamps.csv ('file,t_s' rows) in this folder; pass --fps to space its images evenly\n");
  // What keeps `events` fast: the front loads none of the libraries that cost leosim-full its start-up.
  FILE* pipe = ::popen(("readelf -d " + std::string(LEOSIM_CLI_PATH)).c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string dynamic;
  std::array<char, 4096> buf{};
  while (size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) dynamic.append(buf.data(), n);
  ASSERT_EQ(::pclose(pipe), 0) << "readelf (binutils) is needed for this check";
  ASSERT_NE(dynamic.find("libOpenEXR"), std::string::npos) << dynamic;
  for (const char* heavy : {"libtorch", "libOpenImageIO", "libembree", "libopencv_videoio", "libopencv_imgcodecs"})
    EXPECT_EQ(dynamic.find(heavy), std::string::npos) << heavy << " in\n" << dynamic;
}

TEST(Cli, AFullDiskIsOneLineWithTheReasonAndLeavesNoTemporary) {
  // A 16 KiB tmpfs (root only; skipped elsewhere) fills before the events of two frames of noise
  // are written, in any format.
  TempDir dir;
  const std::filesystem::path full = dir.path() / "full";
  std::filesystem::create_directories(full);
  if (::geteuid() != 0 || std::system(("mount -t tmpfs -o size=16k tmpfs '" + full.string() + "' 2>/dev/null").c_str()) != 0)
    GTEST_SKIP() << "needs root to mount a small tmpfs";
  const auto sensor = dir.write("sensor.yaml", "sensor: {dvs: {shot_noise_rate_hz: 0, leak_rate_hz: 0}}\n");
  std::uint32_t state = 1;
  for (int i = 0; i < 2; ++i) {
    std::vector<std::uint8_t> px(346 * 260);
    for (auto& p : px) p = static_cast<std::uint8_t>((state = state * 1664525u + 1013904223u) >> 24);  // events that compress badly
    leo::writeImageAtomically(dir.path() / "pngs" / ("f" + std::to_string(i) + ".png"), {346, 260, 1, leo::PixelType::kUint8, {}, false},
                              px.data());
  }
  for (const char* format : {"h5", "txt", "npy", "aedat4"}) {
    const std::string out = (full / (std::string("e.") + format)).string();
    const Result r = run("events -i " + (dir.path() / "pngs").string() + " --fps 100 --sensor " + sensor.string() + " --out " + out);
    EXPECT_EQ(r.rc, 2) << r.output;
    EXPECT_EQ(r.output.rfind("leosim: error: " + out + ": ", 0), 0u) << r.output;
    std::string lower = r.output;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    EXPECT_NE(lower.find("no space left"), std::string::npos) << r.output;  // the reason, in the library's spelling or ours
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_TRUE(std::filesystem::is_empty(full)) << format << ": a temporary was left behind";
    for (const auto& e : std::filesystem::directory_iterator(full)) std::filesystem::remove(e.path());
  }
  std::system(("umount '" + full.string() + "'").c_str());
}

// A job limited to one core (a Slurm task, a container's cpuset): the default thread count is the
// cores the process may use, so TBB has nothing to warn about on stderr.
TEST(Cli, EventsOnOneAllowedCorePrintsNoThreadingWarning) {
  TempDir dir;
  for (int i = 0; i < 2; ++i) {
    std::vector<std::uint8_t> px(346 * 260, static_cast<std::uint8_t>(40 + 80 * i));
    leo::writeImageAtomically(dir.path() / "pngs" / ("f" + std::to_string(i) + ".png"), {346, 260, 1, leo::PixelType::kUint8, {}, false},
                              px.data());
  }
  cpu_set_t all, one;
  ASSERT_EQ(sched_getaffinity(0, sizeof all, &all), 0);
  CPU_ZERO(&one);
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &all)) {
      CPU_SET(c, &one);
      break;
    }
  ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);  // the child inherits it
  const Result r = run("events -i " + (dir.path() / "pngs").string() + " --fps 100 --sensor " + LEOSIM_SOURCE_DIR +
                       "/configs/sensors/davis346.yaml --out " + (dir.path() / "e.h5").string());
  sched_setaffinity(0, sizeof all, &all);
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_EQ(r.output.find("TBB"), std::string::npos) << r.output;
}

TEST(Cli, EvalExpectExitsThreeWhenAThresholdFails) {
  TempDir dir;
  const auto summary = dir.write("summary.json", R"({"detection": {"rate_visible": 0.9, "centre_error_px": {"mean": 1.5}}})");
  const auto loose = dir.write("loose.yaml", "expect:\n  detection.rate_visible: {min: 0.8}\n  detection.centre_error_px.mean: {max: 2}\n");
  const auto tight = dir.write("tight.yaml", "expect:\n  detection.rate_visible: {min: 0.95}\n");
  const Result ok = run("eval --summary " + summary.string() + " --expect " + loose.string());
  EXPECT_EQ(ok.rc, 0) << ok.output;
  EXPECT_NE(ok.output.find("PASS detection.centre_error_px.mean = 1.5 (max 2)"), std::string::npos) << ok.output;
  const Result bad = run("eval --summary " + summary.string() + " --expect " + tight.string());
  EXPECT_EQ(bad.rc, 3) << bad.output;
  EXPECT_NE(bad.output.find("FAIL detection.rate_visible = 0.9 (min 0.95)"), std::string::npos) << bad.output;
  const Result missing = run("eval --summary " + summary.string());
  EXPECT_EQ(missing.rc, 2);
  EXPECT_EQ(missing.output, "leosim: error: --summary: needs --expect (there is nothing to compute from a summary alone)\n");
}

TEST(Cli, EventsFromAFramesFolderLikeV2e) {
  TempDir dir;
  const auto sensor = dir.write(
      "sensor.yaml",
      "camera: {width_px: 8, height_px: 6}\n"
      "sensor: {dvs: {shot_noise_rate_hz: 0, leak_rate_hz: 0}, aps: {frame_rate_hz: 100, exposure_s: 0.001, sub_frames_per_exposure: 1}}\n");
  std::string index = "file,t_s\n";
  for (int i = 0; i < 5; ++i) {
    leo::render::Frame f(8, 6);
    for (auto& y : f.luminance) y = static_cast<float>(100.0 * std::exp(0.5 * i));  // +0.5 log units per frame
    for (size_t k = 0; k < f.rgb.size(); ++k) f.rgb[k] = f.luminance[k / 3];
    leo::render::writeFrameExr((dir.path() / "frames" / ("f" + std::to_string(i) + ".exr")).string(), f);
    index += "f" + std::to_string(i) + ".exr," + std::to_string(0.01 * i) + "\n";
  }
  dir.write("frames/timestamps.csv", index);
  const Result r = run("events --frames " + (dir.path() / "frames").string() + " --sensor " + sensor.string() + " --out " +
                       (dir.path() / "e.txt").string() + " --aps-out " + (dir.path() / "aps").string());
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("5 frames from " + (dir.path() / "frames/timestamps.csv").string() + " over 0.04 s"), std::string::npos)
      << r.output;
  // Exposures at 0, 10, 20 and 30 ms; the one at 40 ms has no frame after its end.
  EXPECT_NE(r.output.find("APS: 4 frames at 100 Hz"), std::string::npos) << r.output;
  for (const char* f : {"000000.png", "000003.exr", "saturation.csv"}) EXPECT_TRUE(std::filesystem::exists(dir.path() / "aps" / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "aps/000004.png"));  // its exposure's end is past the last frame
  // 2 log units over the sequence at θ = 0.2 ± 0.03: about 10 ON events per pixel, 48 pixels.
  const std::string text = leo::testing::readFile(dir.path() / "e.txt");
  const auto lines = std::count(text.begin(), text.end(), '\n') - 1;
  EXPECT_GT(lines, 48 * 7);
  EXPECT_LT(lines, 48 * 13);
  dir.write("frames/timestamps.csv", "file,t_s\nf0.exr,0.0\nf1.exr,0.0\n");
  const Result bad = run("events --frames " + (dir.path() / "frames").string() + " --sensor " + sensor.string() + " --out " +
                         (dir.path() / "e2.txt").string());
  EXPECT_EQ(bad.rc, 2);
  EXPECT_EQ(bad.output,
            "leosim: error: " + (dir.path() / "frames/timestamps.csv").string() + ":3: t_s 0 is not after the previous frame's 0\n");
}

TEST(Cli, ADatasetShardNamesAFewMissingSequencesAndCountsTheRest) {
  // A drawn set's shard leaves most of its sequences to the others: the closing line stays one line.
  TempDir dir;
  const auto config = dir.write(
      "drawn.yaml", "dataset:\n  held_out: none\n  random_sequences:\n    count: 8\n    seed: 5\n    scenario: " + kSource +
                        "/configs/datasets/bases/random.yaml\n    duration_s: 0.04\n    time_sampling: fixed\n"
                        "    render_rate_hz: 100\n    samples_per_pixel: 1\n    max_depth: 1\n    events_per_window: [2000, 3000]\n");
  const Result r = run("dataset " + config.string() + " --out " + (dir.path() / "set").string() + " --shard 0/8");
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("shard 0/8 built 1 sequence(s)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(
                "from 1 of 8 sequences (still missing: random_00001, random_00002, random_00003, random_00004, random_00005 and 2 more)\n"),
            std::string::npos)
      << r.output;
}

TEST(Cli, FailedRunKeepsWhatWasAlreadyWritten) {
  TempDir dir;
  leo::writeFileAtomically(dir.path() / "labels.csv", "earlier results\n");
  const auto f = dir.write("bad.yaml", "seed: -1\n");
  const Result r = run("truth " + f.string() + " --out " + dir.path().string());
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(leo::testing::readFile(dir.path() / "labels.csv"), "earlier results\n");
}

}  // namespace

namespace {

TEST(Cli, StudyConvergenceRejectsBadFlagsWithOneLine) {
  TempDir dir;
  const std::string scenario = kSource + "/configs/scenarios/default.yaml", out = " --out " + (dir.path() / "s").string();
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {Case{"--spp 4,x", "--spp: expected a comma-separated list of sample counts in 1..1048576, got '4,x'"},
                        Case{"--spp 0", "--spp: expected a comma-separated list"},
                        Case{"--reference-spp 0", "--reference-spp: expected an integer in 1..1048576, got 0"},
                        Case{"--start-s 0.7 --end-s 0.5", "study window: expected start < end, got 0.7 .. 0.5 s"},
                        Case{"--rate-hz 0", "--rate-hz: expected a rate in (0, 100000] frames/s, got 0"},
                        Case{"--qualities " + (dir.path() / "missing.yaml").string(), "missing.yaml"}}) {
    const Result r = run("study convergence " + scenario + out + " " + c.args);
    EXPECT_EQ(r.rc, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "s" / "convergence.csv"));
}

TEST(Cli, BenchmarkDetectionRejectsBadInputWithOneLineBeforeAnyWork) {
  TempDir dir;
  const std::string suite = kSource + "/configs/benchmarks/detection/suite.yaml", out = " --out " + (dir.path() / "b").string();
  const std::string junk = dir.write("junk.pt", "not a model").string();
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {Case{suite + " --shard 3/2", "--shard: expected i/n with 0 <= i < n, got 3/2"},
                        Case{suite + " --min-ellipse-iou 1.5", "--min-ellipse-iou: expected a number in (0, 1], got 1.5"},
                        Case{suite + " --threads -1", "--threads: expected an integer >= 0, got -1"},
                        Case{suite + " --model " + junk, "junk.pt: not a leosim ring-filter model (truncated or corrupt)"},
                        Case{(dir.path() / "missing.yaml").string(), "missing.yaml"}}) {
    const Result r = run("benchmark detection " + c.args + out);
    EXPECT_EQ(r.rc, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "b"));
}

TEST(Cli, AMisspeltSubcommandAnEmptyScenarioAndANonFiniteRenderTimeGetOneLine) {
  TempDir dir;
  const std::string empty = dir.write("empty.yaml", "").string();
  const std::string scenario = kSource + "/configs/scenarios/default.yaml", out = (dir.path() / "f.exr").string();
  struct Case {
    std::string args, message;
  };
  for (const Case& c :
       {Case{"frobnicate", "leosim: error: unknown subcommand 'frobnicate' (expected one of: "},
        Case{"-q frobnicate --out x", "unknown subcommand 'frobnicate'"},
        Case{"check " + empty, "empty.yaml:1:1: expected a scenario's settings"},
        Case{"run " + empty + " --out " + (dir.path() / "r").string(), "empty.yaml:1:1: expected a scenario's settings"},
        Case{"render " + scenario + " --out " + out + " --time nan", "--time: expected a finite time in seconds, got nan"},
        Case{"render " + scenario + " --out " + out + " --time inf", "--time: expected a finite time in seconds, got inf"}}) {
    const Result r = run(c.args);
    EXPECT_EQ(r.rc, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "r" / "summary.json"));
}

TEST(Cli, EvalNamesTheLabelsFileWhenItHasNoRowsOrANonFiniteTime) {
  TempDir dir;
  const std::string scenario = kSource + "/configs/scenarios/default.yaml";
  ASSERT_EQ(run("truth " + scenario + " --out " + (dir.path() / "t").string() + " --times 0.1,0.2").rc, 0);
  const std::string text = leo::testing::readFile(dir.path() / "t" / "labels.csv");
  const std::string header = text.substr(0, text.find('\n') + 1),
                    first_row = text.substr(header.size(), text.find('\n', header.size()) - header.size() + 1);
  const std::string no_rows = dir.write("no_rows.csv", header).string();
  const std::string nan_row = dir.write("nan_row.csv", header + first_row + "nan" + first_row.substr(first_row.find(','))).string();
  const std::string detections = dir.write("d.csv", "").string();
  const Result empty = run("eval --detections " + detections + " --labels " + no_rows);
  EXPECT_EQ(empty.rc, 2) << empty.output;
  EXPECT_NE(empty.output.find("no_rows.csv: no ground-truth rows to evaluate against"), std::string::npos) << empty.output;
  const Result nan = run("eval --detections " + detections + " --labels " + nan_row);
  EXPECT_EQ(nan.rc, 2) << nan.output;
  EXPECT_NE(nan.output.find("nan_row.csv:3: column 1 (t_s): expected a finite time in seconds, got nan"), std::string::npos) << nan.output;
}

}  // namespace
