# leo_eventcam: DAVIS-346 sensor physics (optics, DVS, APS) and event files. Knows nothing of how the
# frames were made.
find_package(FlatBuffers CONFIG REQUIRED)
find_program(FLATC flatc REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(ZLIB REQUIRED)  # inflating HDF5 chunks to check them before libhdf5 reads them
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)

# The AEDAT 4 flatbuffer schemas, compiled by flatc into the build tree.
set(AEDAT4_SCHEMAS ${CMAKE_CURRENT_SOURCE_DIR}/schemas/aedat4_ioheader.fbs ${CMAKE_CURRENT_SOURCE_DIR}/schemas/aedat4_events.fbs)
set(AEDAT4_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated/aedat4_ioheader_generated.h ${CMAKE_CURRENT_BINARY_DIR}/generated/aedat4_events_generated.h)
add_custom_command(OUTPUT ${AEDAT4_GENERATED}
  COMMAND ${FLATC} --cpp --scoped-enums -o ${CMAKE_CURRENT_BINARY_DIR}/generated ${AEDAT4_SCHEMAS}
  DEPENDS ${AEDAT4_SCHEMAS}
  COMMENT "flatc: AEDAT 4 schemas")

include(${PROJECT_SOURCE_DIR}/cmake/ros_bags.cmake)
leo_generate_dvs_msgs(${CMAKE_CURRENT_BINARY_DIR}/generated DVS_MSGS_GENERATED)

add_library(leo_eventcam
  src/aps.cpp
  src/dvs.cpp
  src/characterisation/dvs_characterisation.cpp
  src/dvs_presets.cpp
  src/dvs_quiet_pixels.cpp
  src/event_sort.cpp
  src/io/aedat4_events.cpp
  src/io/aps_files.cpp
  src/io/bench_bag.cpp
  src/io/bench_bag_reader.cpp
  src/io/bag_frame_source.cpp
  src/io/bag_images_reader.cpp
  src/io/event_files.cpp
  src/io/frame_channel_pick.cpp
  src/io/frame_exr_file.cpp
  src/io/frame_image_file.cpp
  src/io/frame_pixels.cpp
  src/io/frame_sequence.cpp
  src/io/frame_source.cpp
  src/io/video_frame_source.cpp
  src/io/hdf5_events.cpp
  src/io/hdf5_file_within_bounds.cpp
  src/io/isolated_reader.cpp
  src/io/media_codecs.cpp
  src/io/npy_events.cpp
  src/io/rosbag_events.cpp
  src/io/text_events.cpp
  src/optics.cpp
  ${AEDAT4_GENERATED}
  ${DVS_MSGS_GENERATED}
)
# The quiet-pixel loop vectorises only when comparisons may not trap and sqrt need not set errno;
# neither changes a result (the emulator neither reads FP exceptions nor errno). -fopenmp-simd honours
# its `omp simd` pragmas without OpenMP itself.
set_source_files_properties(src/dvs_quiet_pixels.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-fopenmp-simd")
target_include_directories(leo_eventcam PUBLIC include PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# OpenCV for video frame sources (videoio) and resizing frames to the sensor (imgproc).
target_include_directories(leo_eventcam SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${ROSBAG_INCLUDE_DIRS})
target_link_libraries(leo_eventcam PUBLIC leo_core TBB::tbb PRIVATE HDF5::HDF5 ZLIB::ZLIB OpenImageIO::OpenImageIO OpenEXR::OpenEXR ${OpenCV_LIBS} fmt::fmt flatbuffers::flatbuffers_shared PkgConfig::LZ4 ${ROSBAG_LIBRARIES} Boost::filesystem leo_warnings)
