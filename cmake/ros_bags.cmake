# ROS 1 bags: ROS's bag library and serialisation (Debian's librosbag-storage-dev; its CMake config
# needs ament's Python, so the headers and libraries are found one by one), the messages Debian
# packages (sensor_msgs, geometry_msgs, tf2_msgs: header-only), and the DAVIS ROS driver's dvs_msgs
# and leosim's own leosim_msgs, whose C++ headers ROS's own generator (gencpp, Debian's python3-gencpp) makes
# from eventcam/msg/ into the build tree, with the MD5 sums ROS computes (a test checks EventArray's
# against the driver's). Included by eventcam and by the fuzz targets' own build.
find_path(ROSBAG_INCLUDE_DIR rosbag/bag.h REQUIRED)
find_path(PLUGINLIB_INCLUDE_DIR pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib REQUIRED)  # bag.h's encryptor plugins
find_path(CLASS_LOADER_INCLUDE_DIR class_loader/class_loader.hpp PATH_SUFFIXES class_loader REQUIRED)
find_path(RCPPUTILS_INCLUDE_DIR rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils REQUIRED)
find_path(RCUTILS_INCLUDE_DIR rcutils/types.h PATH_SUFFIXES rcutils REQUIRED)
find_path(AMENT_INDEX_INCLUDE_DIR ament_index_cpp/get_package_prefix.hpp PATH_SUFFIXES ament_index_cpp REQUIRED)
find_path(SENSOR_MSGS_INCLUDE_DIR sensor_msgs/Image.h REQUIRED)
find_path(TF2_MSGS_INCLUDE_DIR tf2_msgs/TFMessage.h REQUIRED)
find_path(GEOMETRY_MSGS_INCLUDE_DIR geometry_msgs/TransformStamped.h REQUIRED)
set(ROSBAG_INCLUDE_DIRS ${SENSOR_MSGS_INCLUDE_DIR} ${TF2_MSGS_INCLUDE_DIR} ${GEOMETRY_MSGS_INCLUDE_DIR} ${ROSBAG_INCLUDE_DIR} ${PLUGINLIB_INCLUDE_DIR} ${CLASS_LOADER_INCLUDE_DIR} ${RCPPUTILS_INCLUDE_DIR} ${RCUTILS_INCLUDE_DIR}
    ${AMENT_INDEX_INCLUDE_DIR})
set(ROSBAG_LIBRARIES)
foreach(lib rosbag_storage roscpp_serialization rostime cpp_common console_bridge class_loader ament_index_cpp rcpputils rcutils)
  find_library(ROS_${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND ROSBAG_LIBRARIES ${ROS_${lib}_LIBRARY})
endforeach()
find_package(Boost REQUIRED COMPONENTS filesystem)
list(APPEND ROSBAG_LIBRARIES Boost::filesystem)
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)  # Debian's, which has genmsg
set(LEO_DVS_MSG_DIR ${CMAKE_CURRENT_LIST_DIR}/../eventcam/msg)

# dvs_msgs/Event.h and EventArray.h under OUT_DIR/dvs_msgs, and leosim_msgs/RingGroundTruth.h under
# OUT_DIR/leosim_msgs; the list of them in OUT_VAR.
function(leo_generate_dvs_msgs OUT_DIR OUT_VAR)
  set(msg_dir ${LEO_DVS_MSG_DIR})
  set(generated)
  foreach(entry dvs_msgs/Event dvs_msgs/EventArray leosim_msgs/RingGroundTruth)
    get_filename_component(package ${entry} DIRECTORY)
    get_filename_component(msg ${entry} NAME)
    add_custom_command(OUTPUT ${OUT_DIR}/${entry}.h
      COMMAND ${SYSTEM_PYTHON3} /usr/lib/gencpp/gen_cpp.py -p ${package} -o ${OUT_DIR}/${package}
              -I dvs_msgs:${msg_dir}/dvs_msgs -I leosim_msgs:${msg_dir}/leosim_msgs -I std_msgs:${msg_dir}/std_msgs -e /usr/share/gencpp
              ${msg_dir}/${entry}.msg
      DEPENDS ${msg_dir}/${entry}.msg ${msg_dir}/dvs_msgs/Event.msg ${msg_dir}/std_msgs/Header.msg
      COMMENT "gencpp: ${entry}")
    list(APPEND generated ${OUT_DIR}/${entry}.h)
  endforeach()
  set(${OUT_VAR} ${generated} PARENT_SCOPE)
endfunction()
