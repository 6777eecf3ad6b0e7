# leo_sim: configs, the UR5e, trajectories, the bench, ground truth, runs and evaluation. It joins
# the other modules; nothing depends on it but the CLI.
add_library(leo_sim
  # bench/: the bench as a scene: room, lights, mock-up, docking port, textures
  src/bench/augmentation_textures.cpp
  src/bench/bench_materials.cpp
  src/bench/bench_scene.cpp
  src/bench/bench_textures.cpp
  src/bench/docking_port.cpp
  src/bench/docking_port_mesh.cpp
  src/bench/mockup_asset.cpp
  # benchmarks/: the held-out detection benchmark
  src/benchmarks/benchmark_report.cpp
  src/benchmarks/detection_benchmark.cpp
  # config/: YAML configs read into option structs
  src/config/augmentation_config.cpp
  src/config/config_node.cpp
  src/config/config_reader.cpp
  src/config/config_reference.cpp
  src/config/detection_config.cpp
  src/config/run_options_config.cpp
  src/config/scenario_config.cpp
  # datasets/: ring-filter training data
  src/datasets/dataset.cpp
  src/datasets/dataset_draws.cpp
  # io/: PNG files, plots, folder names
  src/io/axis_ticks.cpp
  src/io/folder_name.cpp
  src/io/png_file.cpp
  src/io/time_series_plot.cpp
  # jobs/: shards and Slurm job arrays
  src/jobs/shard.cpp
  src/jobs/slurm_job.cpp
  # report/: `leosim report`, one self-contained HTML page for each kind of folder
  src/report/benchmark_page.cpp
  src/report/convergence_page.cpp
  src/report/dataset_page.cpp
  src/report/csv_table.cpp
  src/report/html_report.cpp
  src/report/lighting_page.cpp
  src/report/report.cpp
  src/report/report_images.cpp
  src/report/run_page.cpp
  # robot/: the UR5e and its trajectories
  src/robot/joint_trajectory.cpp
  src/robot/recorded_trajectory.cpp
  src/robot/trajectory_spec.cpp
  src/robot/ur5e.cpp
  # run/: `leosim run` and `leosim events`: schedule, render, sensor chain, checkpoints, outputs
  src/run/expectations.cpp
  src/run/frames_to_events.cpp
  src/run/render_quality.cpp
  src/run/render_schedule.cpp
  src/run/run.cpp
  src/run/run_bag.cpp
  src/run/run_checkpoint.cpp
  src/run/run_figures.cpp
  src/run/run_finish.cpp
  src/run/run_manifest.cpp
  src/run/run_options.cpp
  src/run/run_plots.cpp
  src/run/run_simulate.cpp
  src/run/run_size.cpp
  src/run/saturation_csv.cpp
  src/run/sensor_chain.cpp
  # studies/: the convergence and lighting studies
  src/studies/convergence_metrics.cpp
  src/studies/convergence_report.cpp
  src/studies/convergence_study.cpp
  src/studies/lighting_study.cpp
  src/studies/sensor_characterisation.cpp
  # truth/: ring ground truth, labels.csv, scoring
  src/truth/evaluation.cpp
  src/truth/labels_csv.cpp
  src/truth/recorded_truth.cpp
  src/truth/ring_truth.cpp
)
target_include_directories(leo_sim PUBLIC include)
# The reports inline Chart.js as Debian packages it (libjs-chart.js), and their own script.
find_file(LEO_CHART_JS chart.min.js PATHS /usr/share/javascript/chart.js NO_DEFAULT_PATH)
if(NOT LEO_CHART_JS)
  message(FATAL_ERROR "Chart.js not found in /usr/share/javascript/chart.js (tools/install-deps.sh installs libjs-chart.js)")
endif()
include(${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake)
leo_embed_text(leo_sim kChartJsSource ${LEO_CHART_JS})
leo_embed_text(leo_sim kReportJsSource ${CMAKE_CURRENT_SOURCE_DIR}/src/report/report.js)
target_link_libraries(leo_sim
  PUBLIC leo_core leo_camera leo_render leo_eventcam leo_detect Eigen3::Eigen nlohmann_json::nlohmann_json ${OpenCV_LIBS}
  PRIVATE yaml-cpp leo_warnings)
target_include_directories(leo_sim SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
