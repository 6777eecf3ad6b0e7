#pragma once
// The bag readers' work, in the process that calls it: leosim runs each in a child
// (bag_messages.h: readBagIsolated), the fuzz target in a server process of its own, so that it
// sees a fault in leosim's code apart from one in ROS's bag library. The string readers return
// what the child hands its parent (bench_bag_reader.cpp and bag_frame_source.cpp decode it).
#include <filesystem>
#include <string>

#include "leo/eventcam/io/event_files.h"

namespace leo::eventcam {

// Events on the topic streamed with sendToParent (dropped where there is no parent); returns the
// sensor size the first message states.
EventFileInfo readEventsBagInThisProcess(const std::filesystem::path& path, const std::string& topic);
std::string readJointStatesBagInThisProcess(const std::filesystem::path& path, const std::string& topic);
std::string readTransformsBagInThisProcess(const std::filesystem::path& path, const std::string& topic);
std::string readImagesBagInThisProcess(const std::filesystem::path& path, const std::string& topic);

}  // namespace leo::eventcam
