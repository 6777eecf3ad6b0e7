// The ROS bag readers (events, joint states, transforms, APS images), as their reading child runs
// them, in a server process this target keeps (library_fault_server.h): a fault in ROS's bag
// library, or in its header code (namespaces rosbag and ros, compiled into whoever includes it), is
// what production's child turns into an InputError; a fault in leosim's readers is a finding.
#include <dlfcn.h>
#include <rosbag/bag.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>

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

// ROS's own definition of a function this target defines again, in the library it came from.
template <class Real>
Real realFunction(const char* mangled_name) {
  void* real = dlsym(RTLD_NEXT, mangled_name);
  if (!real) std::abort();
  return reinterpret_cast<Real>(real);
}

}  // namespace

namespace ros::package {
// Every rosbag::Bag's plugin loader asks rospack where its package and its encryptor plugins are,
// and rospack answers each question by crawling /usr/share (~8,000 stats, ~20 ms under ASan): the
// same answers for every input. Each asked once, of ROS's own function, and remembered (in the
// parent, before the first server is forked from it).
std::string getPath(const std::string& package) {
  static const auto real =
      realFunction<std::string (*)(const std::string&)>("_ZN3ros7package7getPathERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEE");
  static std::map<std::string, std::string> answers;
  auto found = answers.find(package);
  if (found == answers.end()) found = answers.emplace(package, real(package)).first;
  return found->second;
}

void getPlugins(const std::string& package, const std::string& attribute, std::vector<std::string>& plugins, bool force_recrawl) {
  using Real = void (*)(const std::string&, const std::string&, std::vector<std::string>&, bool);
  static const auto real =
      realFunction<Real>("_ZN3ros7package10getPluginsERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEES8_RSt6vectorIS6_SaIS6_EEb");
  static std::map<std::pair<std::string, std::string>, std::vector<std::string>> answers;
  const auto key = std::make_pair(package, attribute);
  auto found = answers.find(key);
  if (found == answers.end()) {
    std::vector<std::string> paths;
    real(package, attribute, paths, force_recrawl);
    found = answers.emplace(key, paths).first;
  }
  plugins.insert(plugins.end(), found->second.begin(), found->second.end());
}
}  // namespace ros::package

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  initialiseLibraryFaultServer();
  g_fault_server.target = "fuzz_events_bag";
  g_fault_server.isLibraryFrame = isRosFrame;
  g_fault_server.read = readEveryTopic;
  // A bag made here, so that every server forked from this process knows rospack's answers and finds
  // the encryptor plugins' library loaded (each rosbag::Bag's plugin loader would dlopen and
  // relocate it again: a fifth of a campaign's time). Production's reading child loads it once too.
  static rosbag::Bag keeps_the_plugins_loaded;
  // Four readers open the bag, each a rosbag::Bag: ~15 ms an input under ASan, ~60-75 inputs/s
  // (~25 when each asked rospack).
  g_fault_server.slow_input_cpu_s = 0.1;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return readInServer(leo::fuzz::writeInput("events.bag", data, size)) ? 0 : -1;  // -1: run, but kept out of the corpus
}
