find_package(GTest REQUIRED)
include(GoogleTest)

# Core unit tests: also built and run under ASan+UBSan by scripts/test.sh.
add_executable(intent_core_tests
  core/motion/test_kd_tree.cpp
  core/motion/test_preferred_velocity.cpp
  core/motion/test_velocity_obstacle.cpp
  core/motion/test_velocity_selection.cpp
  core/motion/test_counterfactual.cpp
  core/motion/test_walls.cpp
  core/sim/test_scenarios.cpp
  core/inference/test_goal_set.cpp
  core/inference/test_motion_fit.cpp
  core/inference/test_goal_inference.cpp
)
target_link_libraries(intent_core_tests PRIVATE intent_core GTest::gtest_main intent_warnings)
gtest_discover_tests(intent_core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)

if(NOT INTENT_CORE_TESTS_ONLY)
  add_executable(intent_runtime_tests runtime/test_thread_pool.cpp runtime/test_parallel_step.cpp)
  target_link_libraries(intent_runtime_tests PRIVATE intent_runtime GTest::gtest_main intent_warnings)
  gtest_discover_tests(intent_runtime_tests PROPERTIES LABELS runtime DISCOVERY_TIMEOUT 60)

  # The command line as a user runs it.
  add_test(NAME cli.sim_swap_json
           COMMAND $<TARGET_FILE:intent-sim> --scenario swap --json)
  set_tests_properties(cli.sim_swap_json PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "\"all_reached\":true.*\"min_separation\":")
  add_test(NAME cli.sim_bad_arguments_exit_2
           COMMAND sh -c "$<TARGET_FILE:intent-sim> --scenario nowhere; test $? -eq 2")
  add_test(NAME cli.sim_missing_scenario_exit_2
           COMMAND sh -c "$<TARGET_FILE:intent-sim> --agents 5 2>&1 | grep -q usage && { $<TARGET_FILE:intent-sim> --agents 5; test $? -eq 2; }")
  add_test(NAME cli.sim_bad_count_exit_2
           COMMAND sh -c "$<TARGET_FILE:intent-sim> --scenario circle --agents -3; test $? -eq 2")
  set_tests_properties(cli.sim_bad_arguments_exit_2 cli.sim_missing_scenario_exit_2
                       cli.sim_bad_count_exit_2 PROPERTIES LABELS cli)

  add_subdirectory(bench)
endif()
