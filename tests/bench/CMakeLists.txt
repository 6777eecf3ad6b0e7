find_package(benchmark REQUIRED)
add_executable(leo_benchmarks detection_bench.cpp dvs_bench.cpp event_sort_bench.cpp ground_truth_bench.cpp heap_setup.cpp render_bench.cpp)
target_link_libraries(leo_benchmarks PRIVATE leo_sim benchmark::benchmark benchmark::benchmark_main leo_warnings)
target_compile_definitions(leo_benchmarks PRIVATE LEOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
