# leo_eventcam: DAVIS-346 sensor physics (optics, DVS, APS) and event files. Knows nothing of how the
# frames were made.
add_library(leo_eventcam
  src/dvs.cpp
  src/io/event_files.cpp
  src/io/frame_sequence.cpp
  src/io/hdf5_events.cpp
  src/io/npy_events.cpp
  src/io/text_events.cpp
  src/optics.cpp
)
target_include_directories(leo_eventcam PUBLIC include)
target_link_libraries(leo_eventcam PUBLIC leo_core TBB::tbb PRIVATE HDF5::HDF5 OpenImageIO::OpenImageIO fmt::fmt leo_warnings)
