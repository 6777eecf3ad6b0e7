# libFuzzer targets for every reader of user files, built on their own with clang, ASan and UBSan:
#   cmake -S tests/fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build/fuzz
# Each target compiles the reader's own sources (the rest of leosim, LibTorch and Embree among it,
# is not needed and not instrumented). tests/fuzz/run.sh builds and runs them; README.md says how.
cmake_minimum_required(VERSION 3.25)
project(leosim_fuzz C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(LEO ${CMAKE_CURRENT_SOURCE_DIR}/../..)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(TinyGLTF REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(FlatBuffers CONFIG REQUIRED)
find_program(FLATC flatc REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(OpenCV REQUIRED COMPONENTS core)

include(${LEO}/cmake/ros_bags.cmake)
leo_generate_dvs_msgs(${CMAKE_CURRENT_BINARY_DIR}/generated DVS_MSGS_GENERATED)

set(AEDAT4_SCHEMAS ${LEO}/eventcam/schemas/aedat4_ioheader.fbs ${LEO}/eventcam/schemas/aedat4_events.fbs)
set(AEDAT4_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated/aedat4_ioheader_generated.h ${CMAKE_CURRENT_BINARY_DIR}/generated/aedat4_events_generated.h)
add_custom_command(OUTPUT ${AEDAT4_GENERATED}
  COMMAND ${FLATC} --cpp --scoped-enums -o ${CMAKE_CURRENT_BINARY_DIR}/generated ${AEDAT4_SCHEMAS}
  DEPENDS ${AEDAT4_SCHEMAS})

# Recover from nothing: any UB is a finding.
set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)

set(INCLUDES ${LEO}/core/include ${LEO}/render/include ${LEO}/render/camera/include ${LEO}/eventcam/include ${LEO}/eventcam/src
    ${LEO}/detect/include ${LEO}/sim/include ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(CORE_SOURCES ${LEO}/core/src/atomic_file.cpp ${LEO}/core/src/csv_row.cpp)

function(leo_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${F_SOURCES})
  target_compile_options(${name} PRIVATE ${SANITIZE} -fsanitize=fuzzer-no-link)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_include_directories(${name} PRIVATE ${INCLUDES})
  target_include_directories(${name} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(${name} PRIVATE fmt::fmt Eigen3::Eigen ${F_LIBS})
endfunction()

leo_fuzz_target(fuzz_config SOURCES ${CORE_SOURCES} ${LEO}/sim/src/config/config_node.cpp LIBS yaml-cpp)
leo_fuzz_target(fuzz_gltf SOURCES ${CORE_SOURCES} ${LEO}/render/src/assets/gltf_mesh.cpp LIBS TinyGLTF::TinyGLTF)
leo_fuzz_target(fuzz_timestamps_csv SOURCES ${CORE_SOURCES} ${LEO}/eventcam/src/io/frame_sequence.cpp)
leo_fuzz_target(fuzz_labels_csv SOURCES ${CORE_SOURCES} ${LEO}/sim/src/truth/labels_csv.cpp)
leo_fuzz_target(fuzz_detections_csv SOURCES ${CORE_SOURCES} ${LEO}/detect/src/detections_csv.cpp)

# The event readers once, as a shared library of their own: instrumented like the targets, and a
# module apart from the target and the libraries they trust (libhdf5, ROS's bag library), so that
# the .h5 and .bag targets can tell where their server died.
add_library(leo_fuzz_event_readers SHARED ${CORE_SOURCES} ${LEO}/eventcam/src/io/event_files.cpp ${LEO}/eventcam/src/io/hdf5_events.cpp
    ${LEO}/eventcam/src/io/hdf5_file_within_bounds.cpp ${LEO}/eventcam/src/io/isolated_reader.cpp ${LEO}/eventcam/src/io/text_events.cpp
    ${LEO}/eventcam/src/io/npy_events.cpp ${LEO}/eventcam/src/io/aedat4_events.cpp ${LEO}/eventcam/src/io/rosbag_events.cpp
    ${LEO}/eventcam/src/io/bench_bag.cpp ${LEO}/eventcam/src/io/bench_bag_reader.cpp ${LEO}/eventcam/src/io/bag_images_reader.cpp
    ${AEDAT4_GENERATED}
    ${DVS_MSGS_GENERATED} reader_coverage_counters.cpp)
target_compile_options(leo_fuzz_event_readers PRIVATE ${SANITIZE} -fsanitize=fuzzer-no-link)
target_include_directories(leo_fuzz_event_readers PRIVATE ${INCLUDES})
target_include_directories(leo_fuzz_event_readers SYSTEM PRIVATE ${ROSBAG_INCLUDE_DIRS})
target_link_libraries(leo_fuzz_event_readers PUBLIC fmt::fmt HDF5::HDF5 ZLIB::ZLIB flatbuffers::flatbuffers_shared PkgConfig::LZ4 ${ROSBAG_LIBRARIES})
foreach(format h5 txt npy aedat4 bag)
  leo_fuzz_target(fuzz_events_${format} LIBS leo_fuzz_event_readers)
endforeach()
target_include_directories(fuzz_events_bag SYSTEM PRIVATE ${ROSBAG_INCLUDE_DIRS})
