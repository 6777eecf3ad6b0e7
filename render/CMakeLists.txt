# leo_camera: the calibrated camera model, Eigen only, shared by render (rays), sim (ground truth)
# and detect (ring pose) without dragging Embree into detect.
add_library(leo_camera camera/src/camera_model.cpp)
target_include_directories(leo_camera PUBLIC camera/include)
target_link_libraries(leo_camera PUBLIC Eigen3::Eigen leo_core PRIVATE leo_warnings)

# leo_render: the photometric Embree path tracer.
find_package(TinyGLTF REQUIRED)

add_library(leo_render
  src/assets/gltf_mesh.cpp
  src/color.cpp
  src/diffuse_filter.cpp
  src/embree/ray_packets.cpp
  src/frame.cpp
  src/lights/light.cpp
  src/materials/material.cpp
  src/path_batch.cpp
  src/path_tracer.cpp
  src/static_sample_cache.cpp
  src/render_options.cpp
  src/sampling.cpp
  src/scene.cpp
  src/scene_description.cpp
  src/textures/texture_library.cpp
)
# SLEEF: vectorised sin/cos for the direction samplers (sampling.cpp).
find_library(SLEEF_LIBRARY sleef REQUIRED)
find_path(SLEEF_INCLUDE_DIR sleef.h REQUIRED)
target_include_directories(leo_render PUBLIC include)
target_include_directories(leo_render PRIVATE src ${SLEEF_INCLUDE_DIR})
target_link_libraries(leo_render PUBLIC leo_camera leo_core embree TBB::tbb PRIVATE OpenImageIO::OpenImageIO TinyGLTF::TinyGLTF fmt::fmt ${SLEEF_LIBRARY} leo_warnings)
