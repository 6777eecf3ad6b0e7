# The leosim CLI: argument parsing, progress and calls into the libraries; no physics here. Two
# programs (front_main.cpp says why): leosim-full has every subcommand; leosim runs `events` on EXR
# frames itself and hands everything else to leosim-full. Static module libraries and --as-needed keep
# the front's shared libraries to the ones its objects use.
add_library(leosim_cli_common STATIC leosim/cli_main.cpp leosim/cmd_events.cpp)
target_link_libraries(leosim_cli_common PUBLIC leo_sim leo_core CLI11::CLI11 PRIVATE leo_warnings)
target_include_directories(leosim_cli_common PUBLIC leosim)

add_executable(leosim_full
  leosim/main.cpp
  leosim/cmd_assets.cpp
  leosim/cmd_benchmark.cpp
  leosim/cmd_characterise.cpp
  leosim/cmd_check.cpp
  leosim/cmd_config_reference.cpp
  leosim/cmd_dataset.cpp
  leosim/cmd_detect.cpp
  leosim/cmd_train.cpp
  leosim/cmd_render.cpp
  leosim/cmd_report.cpp
  leosim/cmd_run.cpp
  leosim/cmd_slurm.cpp
  leosim/cmd_study.cpp
  leosim/cmd_truth.cpp
  leosim/time_list.cpp
)
set_target_properties(leosim_full PROPERTIES OUTPUT_NAME leosim-full)
target_link_libraries(leosim_full PRIVATE leosim_cli_common leo_sim leo_core CLI11::CLI11 leo_warnings)

add_executable(leosim leosim/front_main.cpp)
target_link_libraries(leosim PRIVATE leosim_cli_common leo_warnings)
# libfmt ahead of every archive: OpenImageIO's headers define fmt's functions inline, so an object of
# ours that includes them (and links OpenImageIO) would otherwise be pulled from its archive to
# provide them. The link map shows what each archive member was pulled in for.
target_link_options(leosim PRIVATE -Wl,--no-as-needed $<TARGET_LINKER_FILE:fmt::fmt> -Wl,--as-needed -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/leosim.map)
# `leosim` execs leosim-full: build both whenever either is asked for.
add_dependencies(leosim leosim_full)
