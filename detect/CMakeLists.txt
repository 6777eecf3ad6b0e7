# leo_detect: events → docking-port ellipse and ring pose. Knows nothing of rendering or robots.
add_library(leo_detect
  src/conic.cpp
  src/ellipse_fit.cpp
  src/ellipse_ransac.cpp
  src/ring_pose.cpp
)
target_include_directories(leo_detect PUBLIC include)
target_link_libraries(leo_detect PUBLIC leo_core leo_camera Eigen3::Eigen PRIVATE leo_warnings)
