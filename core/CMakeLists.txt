# leo_core: infrastructure every module shares (errors, counter-based RNG, atomic writes, logging,
# progress, build info, atomic image writes). It knows no physics.
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)

configure_file(src/build_info_generated.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info_generated.h @ONLY)

add_custom_target(leo_git_hash
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/git_hash.h
          -P ${PROJECT_SOURCE_DIR}/cmake/write_git_hash.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/git_hash.h
  COMMENT "Recording the git commit")

add_library(leo_core
  src/atomic_file.cpp
  src/csv_row.cpp
  src/heap.cpp
  src/image_file.cpp
  src/kill_point.cpp
  src/build_info.cpp
  src/log.cpp
  src/output_folder.cpp
  src/progress.cpp
  src/quiet_stderr.cpp
  src/srgb.cpp
)
target_include_directories(leo_core PUBLIC include ${RANDOM123_INCLUDE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(leo_core PUBLIC spdlog::spdlog fmt::fmt PRIVATE OpenImageIO::OpenImageIO leo_warnings)
add_dependencies(leo_core leo_git_hash)
