// The ROS bag readers (events, joint states, transforms, APS images), as their reading child runs
// them, in a server process this target keeps (library_fault_server.h): a fault in ROS's bag
// library, or in its header code (namespaces rosbag and ros, compiled into whoever includes it), is
// what production's child turns into an InputError; a fault in leosim's readers is a finding.
#include <dlfcn.h>

#include <cstring>

#include "fuzz_input_file.h"
#include "io/bag_readers_in_process.h"
#include "library_fault_server.h"

namespace {

bool isRosFrame(const Dl_info& frame) {
  for (const char* library : {"librosbag", "libroslz4", "liblz4", "libbz2", "libcpp_common", "librostime", "libroscpp_serialization",
                              "libconsole_bridge", "libboost"})
    if (std::strstr(frame.dli_fname, library)) return true;
  if (!frame.dli_sname) return false;
  for (const char* ros_namespace : {"_ZN6rosbag", "_ZNK6rosbag", "_ZN3ros", "_ZNK3ros"})
    if (std::strncmp(frame.dli_sname, ros_namespace, std::strlen(ros_namespace)) == 0) return true;
  return false;
}

void readEveryTopic(const std::filesystem::path& input) {
  using namespace leo::eventcam;
  // Each reader on its own: one that refuses the bag must not keep the next from reading it.
  for (auto read : {+[](const std::filesystem::path& p) { readEventsBagInThisProcess(p, "/dvs/events"); },
                    +[](const std::filesystem::path& p) { readJointStatesBagInThisProcess(p, "/joint_states"); },
                    +[](const std::filesystem::path& p) { readTransformsBagInThisProcess(p, "/tf"); },
                    +[](const std::filesystem::path& p) { readImagesBagInThisProcess(p, "/dvs/image_raw"); }}) {
    try {
      read(input);
    } catch (const std::exception&) {  // what production's child hands back as an InputError
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  initialiseLibraryFaultServer();
  g_fault_server.target = "fuzz_events_bag";
  g_fault_server.isLibraryFrame = isRosFrame;
  g_fault_server.read = readEveryTopic;
  // Each of the four readers opens the bag, and each rosbag::Bag has rospack look for its package
  // (~8,000 stats over /usr/share on Debian): ~40 ms an input, ~25 inputs/s.
  g_fault_server.slow_input_cpu_s = 0.1;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return readInServer(leo::fuzz::writeInput("events.bag", data, size)) ? 0 : -1;  // -1: run, but kept out of the corpus
}
