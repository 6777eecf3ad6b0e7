#pragma once
// A ROS 1 bag laid out as the bench's recordings are: the DAVIS ROS driver's topics and types
// (/dvs/events dvs_msgs/EventArray, /dvs/image_raw sensor_msgs/Image, /dvs/camera_info
// sensor_msgs/CameraInfo), the UR5e's /joint_states (sensor_msgs/JointState) and /tf
// (tf2_msgs/TFMessage), and leosim's own /leosim/ground_truth (leosim_msgs/RingGroundTruth,
// eventcam/msg/). The writer takes plain structs, so that only this module knows ROS's types; the
// caller (a run) decides what goes in. Stamps are ns from the run's start, as in every event file;
// a record's bag time is its stamp, or ros::TIME_MIN (1 ns) for a stamp of 0.
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "leo/eventcam/aps.h"
#include "leo/eventcam/event.h"
#include "leo/eventcam/io/event_files.h"

namespace leo::eventcam {

inline constexpr const char* kBagImageTopic = "/dvs/image_raw";
inline constexpr const char* kBagCameraInfoTopic = "/dvs/camera_info";
inline constexpr const char* kBagJointStatesTopic = "/joint_states";
inline constexpr const char* kBagTfTopic = "/tf";
inline constexpr const char* kBagGroundTruthTopic = "/leosim/ground_truth";

// A rigid transform: the child frame's origin in the parent (m) and its rotation as a unit quaternion.
struct BagPose {
  std::array<double, 3> translation_m{};
  std::array<double, 4> rotation_wxyz{1.0, 0.0, 0.0, 0.0};
};

struct BagCameraInfo {
  int width = 346, height = 260;
  std::array<double, 9> K{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major
  std::array<double, 5> plumb_bob{};                   // k1, k2, p1, p2, k3 (ROS's order)
};

struct BagTransform {
  std::string parent, child;
  BagPose parent_from_child;
};

struct BagRingTruth {
  bool visible = false, in_front = false;
  BagPose cam_from_ring;
  bool ellipse_valid = false, ellipse_exact = false;
  double ellipse_cx_px = 0, ellipse_cy_px = 0, ellipse_a_px = 0, ellipse_b_px = 0, ellipse_angle_deg = 0;
  double centre_u_px = 0, centre_v_px = 0;
};

class BenchBagWriter {
 public:
  // Writes into a temporary beside path; close() renames it there, so a killed writer leaves no bag.
  // camera_frame: the frame_id of the DAVIS's messages.
  explicit BenchBagWriter(const std::filesystem::path& path, std::string camera_frame = kBagCameraFrame);
  ~BenchBagWriter();
  BenchBagWriter(const BenchBagWriter&) = delete;
  BenchBagWriter& operator=(const BenchBagWriter&) = delete;

  // Batched as the driver batches them (1/30 s slices), each array stamped with its last event.
  void events(const EventStream& events, const EventFileInfo& info);
  // The APS frame as mono16 or rgb16, DN << (16 - adc_bits) as in aps/NNNNNN.png, stamped at its
  // exposure's end.
  void apsFrame(const ApsFrame& frame, int adc_bits);
  void cameraInfo(std::int64_t t_ns, const BagCameraInfo& info);
  void jointStates(std::int64_t t_ns, const std::vector<std::string>& names, const std::vector<double>& position_rad);
  void transforms(std::int64_t t_ns, const std::vector<BagTransform>& transforms);
  void groundTruth(std::int64_t t_ns, const BagRingTruth& truth);
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A recorded robot state: the joints by name, positions in rad, as sensor_msgs/JointState has them.
struct BagJointState {
  std::int64_t t_ns = 0;  // the header's stamp
  std::vector<std::string> names;
  std::vector<double> position_rad;
};

// Every message on the topic, in bag order; InputError for a bag that is not one, a topic with no
// messages or of another type, a message whose positions do not match its names, or stamps that go
// back. Read in a child process, as the events are (a corrupt bag can only kill the child).
std::vector<BagJointState> readJointStatesBag(const std::filesystem::path& path, const std::string& topic = kBagJointStatesTopic);

// One tf2_msgs/TFMessage: its transforms (each stamped in its own header; t_ns is the first's).
struct BagTransformMessage {
  std::int64_t t_ns = 0;
  std::vector<BagTransform> transforms;
};

// Every message on the topic, in bag order; InputError as for the joint states (a bag that is not
// one, no messages, another type, stamps that go back).
std::vector<BagTransformMessage> readTransformsBag(const std::filesystem::path& path, const std::string& topic = kBagTfTopic);

}  // namespace leo::eventcam
