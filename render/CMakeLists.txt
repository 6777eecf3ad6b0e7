# leo_camera: the calibrated camera model, Eigen only, shared by render (rays), sim (ground truth)
# and detect (ring pose) without dragging Embree into detect.
add_library(leo_camera camera/src/camera_model.cpp)
target_include_directories(leo_camera PUBLIC camera/include)
target_link_libraries(leo_camera PUBLIC Eigen3::Eigen leo_core PRIVATE leo_warnings)
