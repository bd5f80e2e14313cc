find_package(benchmark REQUIRED)
add_executable(intent-bench bench_hrvo.cpp bench_inference.cpp bench_tracking.cpp)
target_link_libraries(intent-bench PRIVATE intent_core intent_runtime benchmark::benchmark_main
                      intent_warnings)
# Built, never run as a timed test; a one-pass smoke run only checks it still starts.
add_test(NAME bench.lists COMMAND $<TARGET_FILE:intent-bench> --benchmark_list_tests)
set_tests_properties(bench.lists PROPERTIES LABELS bench PASS_REGULAR_EXPRESSION "BM_HrvoStep/")

# intentd's pipeline in-process (needs the server library and the site files of the tree).
add_executable(intent-bench-pipeline bench_pipeline.cpp bench_central_tick.cpp)
target_link_libraries(intent-bench-pipeline PRIVATE intent_server benchmark::benchmark_main intent_warnings)
target_compile_definitions(intent-bench-pipeline PRIVATE INTENT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_test(NAME bench.pipeline_lists COMMAND $<TARGET_FILE:intent-bench-pipeline> --benchmark_list_tests)
set_tests_properties(bench.pipeline_lists PROPERTIES LABELS bench PASS_REGULAR_EXPRESSION "BM_ArrivalTick/")

# Not a benchmark of ours: measures the machine's own preemptions (see docs/benchmarks.md).
add_executable(intent-stall-probe stall_probe.cpp)
target_link_libraries(intent-stall-probe PRIVATE Threads::Threads intent_warnings)
