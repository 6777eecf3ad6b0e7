# leo_sim: configs, the UR5e, trajectories, the bench, ground truth, runs and evaluation. It joins
# the other modules; nothing depends on it but the CLI.
add_library(leo_sim
  src/augmentation_textures.cpp
  src/benchmarks/benchmark_report.cpp
  src/benchmarks/detection_benchmark.cpp
  src/bench_scene.cpp
  src/bench_textures.cpp
  src/config/config_node.cpp
  src/dataset.cpp
  src/dataset_draws.cpp
  src/config/augmentation_config.cpp
  src/config/config_reader.cpp
  src/config/run_options_config.cpp
  src/config/scenario_config.cpp
  src/config/detection_config.cpp
  src/docking_port.cpp
  src/docking_port_mesh.cpp
  src/evaluation.cpp
  src/folder_name.cpp
  src/frames_to_events.cpp
  src/sensor_chain.cpp
  src/expectations.cpp
  src/joint_trajectory.cpp
  src/labels_csv.cpp
  src/lighting_study.cpp
  src/mockup_asset.cpp
  src/png_file.cpp
  src/ring_truth.cpp
  src/render_schedule.cpp
  src/render_quality.cpp
  src/run_options.cpp
  src/run_size.cpp
  src/bench_materials.cpp
  src/run.cpp
  src/run_figures.cpp
  src/run_finish.cpp
  src/run_simulate.cpp
  src/studies/convergence_metrics.cpp
  src/studies/convergence_report.cpp
  src/studies/convergence_study.cpp
  src/run_checkpoint.cpp
  src/run_plots.cpp
  src/saturation_csv.cpp
  src/shard.cpp
  src/slurm_job.cpp
  src/run_manifest.cpp
  src/time_series_plot.cpp
  src/trajectory_spec.cpp
  src/ur5e.cpp
)
target_include_directories(leo_sim PUBLIC include)
target_link_libraries(leo_sim
  PUBLIC leo_core leo_camera leo_render leo_eventcam leo_detect Eigen3::Eigen nlohmann_json::nlohmann_json ${OpenCV_LIBS}
  PRIVATE yaml-cpp leo_warnings)
target_include_directories(leo_sim SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
