// A run's ROS bag as the bench's tools see it: ROS's Python reader (python3-rosbag) finds the run's
// events on /dvs/events, the same as the run's other event files, and `leosim detect` on the bag
// finds what the run's own detection found.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "leo/core/time.h"
#include "leo/eventcam/io/event_files.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/robot/ur5e.h"
#include "leo/sim/run/saturation_csv.h"
#include "leo/sim/truth/labels_csv.h"
#include "bag_run.h"
#include "leosim_process.h"
#include "system_python.h"
#include "temp_dir.h"

namespace {
namespace fs = std::filesystem;
using leo::testing::readFile;
using leo::testing::runLeosim;
using leo::testing::TempDir;

TEST(RosBagCli, ARunsBagIsWhatPythonReadsAndWhatTheRunDetected) {
  TempDir dir;
  const std::string src = LEOSIM_SOURCE_DIR;
  const fs::path scenario =
      dir.write("short.yaml", "extends: [" + src + "/configs/scenarios/default.yaml, " + src +
                                  "/configs/presets/quality/legacy_4spp.yaml]\n"
                                  "run: {end_s: 0.3, samples_per_pixel: 1, max_depth: 2, event_formats: [txt, npy, bag]}\n"
                                  "detect: {events_per_window: 3000}\n");
  const fs::path out = dir.path() / "run";
  ASSERT_EQ(runLeosim({"-q", "run", scenario.string(), "--out", out.string()}, dir.path() / "run.log"), 0)
      << readFile(dir.path() / "run.log");

  // Python's reader, to the microsecond as events.txt writes them (rounded), and leosim's own, exact.
  const std::string python = leo::testing::runSystemPython(dir, R"(
import sys, rosbag
with rosbag.Bag(sys.argv[1]) as bag:
    for _, msg, _ in bag.read_messages(topics=["/dvs/events"]):
        for e in msg.events:
            print("%.6f %d %d %d" % ((e.ts.to_nsec() + 500) // 1000 / 1e6, e.x, e.y, 1 if e.polarity else 0))
)",
                                                           (out / "events.bag").string());
  const std::string text = readFile(out / "events.txt");
  const std::string body = text.substr(text.find('\n') + 1);
  ASSERT_GT(body.size(), 1000u);
  EXPECT_TRUE(python == body) << "python3-rosbag's events differ from events.txt: " << python.substr(0, 300) << " against "
                              << body.substr(0, 300);
  const leo::eventcam::EventStream bag = leo::eventcam::readEvents(out / "events.bag"), npy = leo::eventcam::readEvents(out / "events.npy");
  ASSERT_EQ(bag.size(), npy.size());
  for (size_t i = 0; i < bag.size(); ++i) {
    ASSERT_EQ(bag[i].t_ns, npy[i].t_ns) << i;
    ASSERT_EQ(bag[i].x, npy[i].x) << i;
    ASSERT_EQ(bag[i].y, npy[i].y) << i;
    ASSERT_EQ(bag[i].polarity, npy[i].polarity) << i;
  }

  // The bag keeps the events' nanoseconds, so its windows are the run's own, to the byte.
  const fs::path detections = dir.path() / "from_bag.csv";
  ASSERT_EQ(
      runLeosim({"-q", "detect", "--events", (out / "events.bag").string(), "--scenario", scenario.string(), "--out", detections.string()},
                dir.path() / "detect.log"),
      0)
      << readFile(dir.path() / "detect.log");
  const std::string found = readFile(detections);
  EXPECT_GT(std::count(found.begin(), found.end(), '\n'), 2) << found;
  EXPECT_TRUE(found == readFile(out / "detections.csv")) << found.substr(0, 400);
}

// What python3-rosbag finds in a run's bag, as JSON lines: the topics and types, and every APS frame
// (its pixels into a file of their own), joint state, transform message and ground-truth message.
constexpr const char* kDumpBag = R"(
import json, os, sys, rosbag
out = sys.argv[2]
with rosbag.Bag(sys.argv[1]) as bag:
    info = bag.get_type_and_topic_info().topics
    print(json.dumps({"topics": {t: info[t].msg_type for t in info}}))
    for k, (_, m, _) in enumerate(bag.read_messages(topics=["/dvs/image_raw"])):
        with open(os.path.join(out, "image_%d.raw" % k), "wb") as f:
            f.write(m.data)
        print(json.dumps({"image": k, "stamp": m.header.stamp.to_nsec(), "encoding": m.encoding, "width": m.width, "height": m.height,
                          "frame": m.header.frame_id}))
    for _, m, _ in bag.read_messages(topics=["/dvs/camera_info"]):
        print(json.dumps({"camera_info": list(m.K), "D": list(m.D), "width": m.width}))
        break
    for _, m, _ in bag.read_messages(topics=["/joint_states"]):
        print(json.dumps({"joints": list(m.position), "names": list(m.name), "stamp": m.header.stamp.to_nsec()}))
    for _, m, _ in bag.read_messages(topics=["/tf"]):
        print(json.dumps({"tf": [[t.header.frame_id, t.child_frame_id, t.transform.translation.x, t.transform.translation.y,
                                  t.transform.translation.z, t.transform.rotation.w, t.transform.rotation.x, t.transform.rotation.y,
                                  t.transform.rotation.z] for t in m.transforms], "stamp": m.transforms[0].header.stamp.to_nsec()}))
    for _, m, _ in bag.read_messages(topics=["/leosim/ground_truth"]):
        print(json.dumps({"truth": list(m.translation_m) + list(m.rotation_wxyz), "visible": m.visible, "stamp": m.header.stamp.to_nsec()}))
)";

Eigen::Isometry3d isometry(const nlohmann::json& t) {  // [parent, child, tx, ty, tz, qw, qx, qy, qz]
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.translation() = Eigen::Vector3d(t[2].get<double>(), t[3].get<double>(), t[4].get<double>());
  x.linear() = Eigen::Quaterniond(t[5].get<double>(), t[6].get<double>(), t[7].get<double>(), t[8].get<double>()).toRotationMatrix();
  return x;
}

TEST(RosBagCli, ARunsBagHoldsTheBenchTopicsAsTheRunsOwnFilesSay) {
  TempDir dir;
  const std::string src = LEOSIM_SOURCE_DIR;
  const leo::testing::BagRun bag_run = leo::testing::runShortBagScenario(dir);
  ASSERT_FALSE(bag_run.out.empty());
  const fs::path& scenario = bag_run.scenario;
  const fs::path& out = bag_run.out;
  const std::string dump = leo::testing::runSystemPython(dir, kDumpBag, (out / "events.bag").string() + " " + dir.path().string());
  std::vector<nlohmann::json> images, joints, tfs, truths;
  nlohmann::json topics, camera_info;
  for (size_t at = 0, end; at < dump.size(); at = end + 1) {
    end = dump.find('\n', at);
    const auto j = nlohmann::json::parse(dump.substr(at, end - at));
    if (j.contains("topics")) topics = j["topics"];
    if (j.contains("image")) images.push_back(j);
    if (j.contains("camera_info")) camera_info = j;
    if (j.contains("joints")) joints.push_back(j);
    if (j.contains("tf")) tfs.push_back(j);
    if (j.contains("truth")) truths.push_back(j);
  }
  EXPECT_EQ(topics, nlohmann::json({{"/dvs/events", "dvs_msgs/EventArray"},
                                    {"/dvs/image_raw", "sensor_msgs/Image"},
                                    {"/dvs/camera_info", "sensor_msgs/CameraInfo"},
                                    {"/joint_states", "sensor_msgs/JointState"},
                                    {"/tf", "tf2_msgs/TFMessage"},
                                    {"/leosim/ground_truth", "leosim_msgs/RingGroundTruth"}}));

  // The APS frames: the aps/ files' pixels, bit for bit, stamped at their exposure's end.
  const auto saturation = leo::sim::readSaturationCsv(out / "saturation.csv");
  ASSERT_EQ(images.size(), saturation.size());
  ASSERT_GE(images.size(), 3u);
  for (size_t k = 0; k < images.size(); ++k) {
    cv::Mat png = cv::imread((out / "aps" / fmt::format("{:06d}.png", saturation[k].frame)).string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(png.depth(), CV_16U);
    if (png.channels() == 3) cv::cvtColor(png, png, cv::COLOR_BGR2RGB);
    EXPECT_EQ(images[k]["encoding"], png.channels() == 3 ? "rgb16" : "mono16");
    EXPECT_EQ(images[k]["stamp"].get<std::int64_t>(), leo::secondsToNs(saturation[k].t_end_s));
    EXPECT_EQ(images[k]["frame"], "camera");
    const std::string raw = readFile(dir.path() / fmt::format("image_{}.raw", k));
    ASSERT_EQ(raw.size(), png.total() * png.elemSize());
    EXPECT_EQ(std::memcmp(raw.data(), png.data, raw.size()), 0) << "frame " << k;  // little-endian, as the PNG decodes here
  }

  // Joints, transforms and truth at every render time: labels.csv's poses to 1e-9, by forward
  // kinematics from the joints and by the transform chain alike.
  const auto labels = leo::sim::readLabelsCsv(out / "labels.csv");
  ASSERT_EQ(joints.size(), labels.size());
  ASSERT_EQ(tfs.size(), labels.size());
  ASSERT_EQ(truths.size(), labels.size());
  const leo::sim::Scenario s = leo::sim::loadScenario(scenario);
  constexpr double kPoseTolerance = 1e-9;
  for (size_t k = 0; k < labels.size(); ++k) {
    SCOPED_TRACE(::testing::Message() << "render time " << labels[k].t_s);
    const Eigen::Isometry3d truth = labels[k].truth.cam_from_ring;
    leo::sim::Joints q;
    for (int j = 0; j < 6; ++j) q[j] = joints[k]["joints"][static_cast<size_t>(j)].get<double>();
    EXPECT_EQ(joints[k]["names"][0].get<std::string>(), "shoulder_pan_joint");
    EXPECT_LT((s.bench.camFromRing(q).matrix() - truth.matrix()).cwiseAbs().maxCoeff(), kPoseTolerance);
    std::map<std::string, Eigen::Isometry3d> parent_from_child;
    for (const auto& t : tfs[k]["tf"]) parent_from_child[t[1].get<std::string>()] = isometry(t);
    ASSERT_EQ(parent_from_child.size(), 5u);
    const Eigen::Isometry3d chain = parent_from_child["camera"].inverse() * parent_from_child["base"] * parent_from_child["tool0"] *
                                    parent_from_child["mockup"] * parent_from_child["ring"];
    EXPECT_LT((chain.matrix() - truth.matrix()).cwiseAbs().maxCoeff(), kPoseTolerance);
    EXPECT_LT((leo::sim::Ur5e::baseFromFlange(q).matrix() - parent_from_child["tool0"].matrix()).cwiseAbs().maxCoeff(), kPoseTolerance);
    const Eigen::Quaterniond q_truth(truth.linear());
    const auto& g = truths[k]["truth"];
    constexpr double kRoundTrip = 1e-12;  // labels.csv's quaternion made a matrix and back
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(g[static_cast<size_t>(c)].get<double>(), truth.translation()[c], kRoundTrip);
    EXPECT_NEAR(std::abs(g[3].get<double>() * q_truth.w() + g[4].get<double>() * q_truth.x() + g[5].get<double>() * q_truth.y() +
                         g[6].get<double>() * q_truth.z()),
                1.0, kRoundTrip);
    EXPECT_EQ(truths[k]["visible"].get<bool>(), labels[k].truth.visible);
    EXPECT_EQ(joints[k]["stamp"].get<std::int64_t>(), leo::secondsToNs(labels[k].t_s));
  }
  ASSERT_TRUE(camera_info.contains("camera_info"));
  EXPECT_EQ(camera_info["width"], 346);
  EXPECT_EQ(camera_info["D"].size(), 5u);

  // The recording scored as a real one: the truth from its joint states, and from its /tf, through
  // the scenario's bench, is the run's own truth, and the scores are the run's.
  const fs::path found = dir.path() / "found.csv";
  ASSERT_EQ(runLeosim({"-q", "detect", "--events", (out / "events.bag").string(), "--scenario", scenario.string(), "--out", found.string()},
                      dir.path() / "detect.log"),
            0)
      << readFile(dir.path() / "detect.log");
  const auto run_summary = nlohmann::json::parse(readFile(out / "summary.json"));
  ASSERT_GE(run_summary["detection"]["windows"].get<int>(), 2);
  for (const char* source : {"joint_states", "tf"}) {
    SCOPED_TRACE(source);
    const fs::path eval = dir.path() / (std::string("eval_") + source);
    ASSERT_EQ(runLeosim({"-q", "eval", "--detections", found.string(), "--bag", (out / "events.bag").string(), "--scenario",
                         scenario.string(), "--truth-from", source, "--out", eval.string()},
                        dir.path() / "eval.log"),
              0)
        << readFile(dir.path() / "eval.log");
    const auto implied = leo::sim::readLabelsCsv(eval / "labels.csv");
    ASSERT_EQ(implied.size(), labels.size());
    for (size_t k = 0; k < labels.size(); ++k) {
      EXPECT_NEAR(implied[k].t_s, labels[k].t_s, 1e-9);
      EXPECT_LT((implied[k].truth.cam_from_ring.matrix() - labels[k].truth.cam_from_ring.matrix()).cwiseAbs().maxCoeff(), kPoseTolerance);
      EXPECT_EQ(implied[k].truth.visible, labels[k].truth.visible);
    }
    const auto scored = nlohmann::json::parse(readFile(eval / "evaluation.json"));
    for (const char* key : {"windows", "visible_windows", "true_positives", "false_positives_visible", "false_positives_not_visible"})
      EXPECT_EQ(scored[key], run_summary["detection"][key]) << key;
  }

  // The bag's APS frames as `leosim events` input: one frame per image, sensed into events.
  const fs::path from_frames = dir.path() / "from_frames.h5";
  ASSERT_EQ(runLeosim({"-q", "events", "-i", (out / "events.bag").string(), "--sensor", src + "/configs/sensors/davis346.yaml", "--out",
                       from_frames.string(), "--cd-m2-per-count", "0.01"},
                      dir.path() / "frames.log"),
            0)
      << readFile(dir.path() / "frames.log");
  EXPECT_GT(leo::eventcam::readEvents(from_frames).size(), 0u);

  // The twin run of the recording: its joint states as the trajectory reproduce the recorded poses
  // (at the render times both runs share: the adaptive schedule follows the motion between them).
  const fs::path twin = dir.path() / "twin";
  ASSERT_EQ(runLeosim({"-q", "run", scenario.string(), "--trajectory-from", (out / "events.bag").string(), "--out", twin.string()},
                      dir.path() / "twin.log"),
            0)
      << readFile(dir.path() / "twin.log");
  const auto twin_labels = leo::sim::readLabelsCsv(twin / "labels.csv");
  size_t shared = 0;
  for (const auto& a : labels)
    for (const auto& b : twin_labels)
      if (a.t_s == b.t_s) {
        ++shared;
        EXPECT_LT((a.truth.cam_from_ring.matrix() - b.truth.cam_from_ring.matrix()).cwiseAbs().maxCoeff(), 1e-6) << a.t_s;
      }
  EXPECT_GE(shared, labels.size() / 3) << "too few render times in common to compare";
}

}  // namespace
