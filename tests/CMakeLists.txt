# One GoogleTest executable per module, every TEST registered with CTest under its own name
# (leo_<module>_tests: Suite.Case), so `ctest -R sim` runs one module.
include(GoogleTest)

function(leo_add_test_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main leo_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE
    LEOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LEOSIM_CLI_PATH="$<TARGET_FILE:leosim>")
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60)
endfunction()

leo_add_test_suite(leo_core_tests
  core/atomic_file_test.cpp
  core/binary_state_test.cpp
  core/order_statistics_test.cpp
  core/progress_test.cpp
  core/rng_test.cpp
  core/time_units_test.cpp
)
target_link_libraries(leo_core_tests PRIVATE leo_core)

leo_add_test_suite(leo_render_tests
  render/bsdf_sampling_test.cpp
  render/camera_model_test.cpp
  render/frame_io_test.cpp
  render/gltf_mesh_test.cpp
  render/light_test.cpp
  render/sampling_strategies_test.cpp
  render/spectra_test.cpp
  render/rgb_upsampling_test.cpp
  render/static_sample_cache_test.cpp
  render/diffuse_filter_test.cpp
  render/path_batch_test.cpp
  render/path_sampler_test.cpp
  render/path_tracer_test.cpp
  render/ray_packets_test.cpp
  render/texture_test.cpp
)
target_link_libraries(leo_render_tests PRIVATE leo_render)
# ray_packets_test.cpp tests render's Embree packet layer, a private header.
target_include_directories(leo_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/render/src)

leo_add_test_suite(leo_eventcam_tests
  eventcam/aps_test.cpp
  eventcam/dvs_kernels_test.cpp
  eventcam/dvs_characterisation_test.cpp
  eventcam/dvs_test.cpp
  eventcam/event_files_test.cpp
  eventcam/event_sort_test.cpp
  eventcam/dvs_presets_test.cpp
  eventcam/frame_source_test.cpp
  eventcam/hdf5_events_bounds_test.cpp
  eventcam/isolated_reader_test.cpp
  eventcam/rosbag_events_test.cpp
)
target_link_libraries(leo_eventcam_tests PRIVATE leo_eventcam ${OpenCV_LIBS} HDF5::HDF5)  # HDF5: tests write crafted files
target_include_directories(leo_eventcam_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# The kernel tests reach the emulator's internal headers.
target_include_directories(leo_eventcam_tests PRIVATE ${PROJECT_SOURCE_DIR}/eventcam/src)

leo_add_test_suite(leo_detect_tests
  detect/background_activity_filter_test.cpp
  detect/circle_pose_branches_test.cpp
  detect/conic_test.cpp
  detect/ellipse_overlap_test.cpp
  detect/ellipse_ransac_test.cpp
  detect/marker_fit_test.cpp
  detect/ellipse_refine_test.cpp
  detect/pipeline_test.cpp
  detect/pose_tracker_test.cpp
  detect/ring_filter_test.cpp
  detect/ring_pose_test.cpp
  detect/skeleton_test.cpp
  detect/track_smoother_test.cpp
)
target_link_libraries(leo_detect_tests PRIVATE leo_detect ${OpenCV_LIBS})  # OpenCV: the thinning test compares with ximgproc's
target_include_directories(leo_detect_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

leo_add_test_suite(leo_sim_tests
  sim/axis_ticks_test.cpp
  sim/bench_scene_test.cpp
  sim/config_test.cpp
  sim/option_archive_test.cpp
  sim/recorded_trajectory_test.cpp
  sim/option_defaults_rule_test.cpp
  sim/convergence_study_test.cpp
  sim/dataset_draws_test.cpp
  sim/dataset_test.cpp
  sim/documented_keys_test.cpp
  sim/shipped_sensors_test.cpp
  sim/detection_benchmark_test.cpp
  sim/evaluation_test.cpp
  sim/expectations_test.cpp
  sim/frames_to_events_test.cpp
  sim/joint_trajectory_test.cpp
  sim/labels_csv_test.cpp
  sim/saturation_csv_test.cpp
  sim/lighting_study_test.cpp
  sim/mockup_asset_test.cpp
  sim/ring_truth_test.cpp
  sim/run_figures_test.cpp
  sim/run_manifest_test.cpp
  sim/scenario_test.cpp
  sim/slurm_job_test.cpp
  sim/ur5e_test.cpp
)
target_link_libraries(leo_sim_tests PRIVATE leo_sim)
add_dependencies(leo_sim_tests leosim)  # the Slurm scripts run the CLI

leo_add_test_suite(leo_cli_tests
  cli/cli_test.cpp
  cli/resume_test.cpp
  cli/shipped_resume_test.cpp
  cli/rosbag_cli_test.cpp
  cli/bench_recording_test.cpp
  cli/train_init_test.cpp
)
add_dependencies(leo_cli_tests leosim)
target_link_libraries(leo_cli_tests PRIVATE leo_core leo_render leo_eventcam leo_detect leo_sim nlohmann_json::nlohmann_json)

# One test per case of tests/bad_inputs/*.cases; a changed corpus rebuilds the runner, so that CTest
# discovers the cases anew.
leo_add_test_suite(leo_bad_input_tests cli/bad_input_corpus_test.cpp)
add_dependencies(leo_bad_input_tests leosim)
file(GLOB LEO_BAD_INPUT_CASES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/*.cases)
set_source_files_properties(cli/bad_input_corpus_test.cpp PROPERTIES OBJECT_DEPENDS "${LEO_BAD_INPUT_CASES}")

if(LEOSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# A real single-host Slurm cluster, started and stopped by the test (skipped where slurm-wlm and
# munge are missing or it is not root).
add_test(NAME slurm.ClusterBuildsEqualLocalBuilds COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:leosim> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm.ClusterBuildsEqualLocalBuilds PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS slurm)

# Every function in sim/ under 80 lines (clang-tidy's readability-function-size).
add_test(NAME lint.FunctionsUnder80Lines COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lint/function_size.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(lint.FunctionsUnder80Lines PROPERTIES TIMEOUT 600 LABELS lint)
# Every relative link in the tracked Markdown files resolves (a clone has nothing outside it).
# Every kind of report page, loaded offline in headless Chromium; the screenshots stay in
# report_artifacts/screenshots/ of the build folder.
add_test(NAME report.EveryKindOfPageLoadsInChromium
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report/report_in_chromium.py $<TARGET_FILE:leosim> ${PROJECT_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/report_artifacts)
set_tests_properties(report.EveryKindOfPageLoadsInChromium PROPERTIES TIMEOUT 900 LABELS report)
add_test(NAME lint.CodeIsClangFormatted COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lint/clang_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(lint.CodeIsClangFormatted PROPERTIES TIMEOUT 300 LABELS lint)
add_test(NAME lint.MarkdownLinksResolve COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lint/markdown_links.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(lint.MarkdownLinksResolve PROPERTIES TIMEOUT 60 LABELS lint)

# Every reader of user files under libFuzzer (tests/fuzz/), 5 s a target: a smoke that the targets
# build and hold; the long run is `tests/fuzz/run.sh --runs 1000000`. Skipped without clang.
add_test(NAME fuzz.Smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run.sh 5 ${CMAKE_BINARY_DIR}/fuzz)
set_tests_properties(fuzz.Smoke PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS fuzz)
