# The leosim CLI: argument parsing, progress and calls into the libraries; no physics here.
add_executable(leosim
  leosim/main.cpp
  leosim/cmd_assets.cpp
  leosim/cmd_check.cpp
  leosim/cmd_dataset.cpp
  leosim/cmd_detect.cpp
  leosim/cmd_events.cpp
  leosim/cmd_train.cpp
  leosim/cmd_render.cpp
  leosim/cmd_run.cpp
  leosim/cmd_study.cpp
  leosim/cmd_truth.cpp
  leosim/time_list.cpp
)
target_link_libraries(leosim PRIVATE leo_sim leo_core CLI11::CLI11 leo_warnings)
target_include_directories(leosim PRIVATE leosim)
