# leo_detect: events → docking-port ellipse and ring pose. Knows nothing of rendering or robots.
add_library(leo_detect
  src/conic.cpp
  src/detections_csv.cpp
  src/ellipse_fit.cpp
  src/ellipse_refine.cpp
  src/ellipse_ransac.cpp
  src/event_window.cpp
  src/pipeline.cpp
  src/ring_filter.cpp
  src/ring_pose.cpp
  src/skeleton.cpp
  src/trace_image.cpp
  src/training_set.cpp
)
target_include_directories(leo_detect PUBLIC include)
target_link_libraries(leo_detect PUBLIC leo_core leo_camera leo_eventcam Eigen3::Eigen PRIVATE ${OpenCV_LIBS} ${TORCH_LIBRARIES} fmt::fmt leo_warnings)
target_include_directories(leo_detect SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
