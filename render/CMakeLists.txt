# leo_camera: the calibrated camera model, Eigen only, shared by render (rays), sim (ground truth)
# and detect (ring pose) without dragging Embree into detect.
add_library(leo_camera camera/src/camera_model.cpp)
target_include_directories(leo_camera PUBLIC camera/include)
target_link_libraries(leo_camera PUBLIC Eigen3::Eigen leo_core PRIVATE leo_warnings)

# leo_render: the photometric Embree path tracer.
find_package(TinyGLTF REQUIRED)

# The tables of assets/spectra/, compiled in (spectrum_csv.h: shippedSpectrumTable); editing one
# re-runs this configuration.
file(GLOB LEO_SPECTRA_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/spectra/*.csv)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${LEO_SPECTRA_FILES})
set(LEO_SPECTRA_ENTRIES "")
foreach(spectrum_file ${LEO_SPECTRA_FILES})
  get_filename_component(spectrum_name "${spectrum_file}" NAME)
  file(READ "${spectrum_file}" spectrum_text)
  string(APPEND LEO_SPECTRA_ENTRIES "      {\"${spectrum_name}\", R\"leosim(${spectrum_text})leosim\"},\n")
endforeach()
configure_file(src/spectra/shipped_spectra.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/shipped_spectra.cpp @ONLY)

add_library(leo_render
  ${CMAKE_CURRENT_BINARY_DIR}/generated/shipped_spectra.cpp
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
  src/spectra/lamp_spectra.cpp
  src/spectra/photometry.cpp
  src/spectra/rgb_upsampling.cpp
  src/spectra/spectrum.cpp
  src/spectra/spectrum_csv.cpp
  src/textures/texture_library.cpp
)
# SLEEF: vectorised sin/cos for the direction samplers (sampling.cpp).
find_library(SLEEF_LIBRARY sleef REQUIRED)
find_path(SLEEF_INCLUDE_DIR sleef.h REQUIRED)
target_include_directories(leo_render PUBLIC include)
target_include_directories(leo_render PRIVATE src ${SLEEF_INCLUDE_DIR})
target_link_libraries(leo_render PUBLIC leo_camera leo_core embree TBB::tbb PRIVATE OpenImageIO::OpenImageIO TinyGLTF::TinyGLTF fmt::fmt ${SLEEF_LIBRARY} leo_warnings)
