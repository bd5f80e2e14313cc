find_package(GTest REQUIRED)
include(GoogleTest)

# Core unit tests: also built and run under ASan+UBSan by scripts/test.sh.
add_executable(intent_core_tests
  core/motion/test_kd_tree.cpp
  core/motion/test_preferred_velocity.cpp
  core/motion/test_velocity_obstacle.cpp
  core/motion/test_velocity_selection.cpp
  core/motion/test_counterfactual.cpp
  core/motion/test_hrvo_decision.cpp
  core/motion/test_walls.cpp
  core/sim/test_scenarios.cpp
  core/sim/test_demo_world.cpp
  core/inference/test_goal_set.cpp
  core/inference/test_motion_fit.cpp
  core/inference/test_goal_inference.cpp
  core/inference/test_prediction.cpp
  core/inference/test_goal_prior.cpp
  core/inference/test_route_map.cpp
  core/eval/test_goal_evaluation.cpp
  core/eval/test_goal_scores.cpp
  core/eval/test_path_evaluation.cpp
  core/metrics/test_annotated_identities.cpp
  core/metrics/test_clear_mot.cpp
  core/metrics/test_error_breakdown.cpp
  core/metrics/test_gated_assignment.cpp
  core/metrics/test_nearest_pairs.cpp
  core/tracking/test_kalman_tracker.cpp
  core/tracking/test_kclusterize.cpp
  core/tracking/test_local_tracker.cpp
  core/tracking/test_global_fusion.cpp
  core/tracking/test_camera_clock.cpp
  core/tracking/test_one_per_detection.cpp
  core/tracking/test_neighbourhood.cpp
  core/tracking/test_track_book.cpp
  core/tracking/test_seeded_clusters.cpp
  core/tracking/test_cv_kalman.cpp
  core/tracking/test_appearance.cpp
  core/vision/test_foot_uncertainty.cpp
  core/vision/test_person_size.cpp
  core/common/test_finite_number.cpp
  core/vision/test_background_detector.cpp
  core/vision/test_colour_histogram.cpp
  core/planning/test_robot_planner.cpp
  core/planning/test_floor_guard.cpp
)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
target_link_libraries(intent_core_tests PRIVATE intent_core opencv_imgproc GTest::gtest_main intent_warnings)
gtest_discover_tests(intent_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

if(NOT INTENT_CORE_TESTS_ONLY)
  add_executable(intent_runtime_tests runtime/test_thread_pool.cpp runtime/test_parallel_step.cpp)
  target_link_libraries(intent_runtime_tests PRIVATE intent_runtime GTest::gtest_main intent_warnings)
  gtest_discover_tests(intent_runtime_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS runtime)

  # The command line as a user runs it.
  add_test(NAME cli.sim_swap_json
           COMMAND $<TARGET_FILE:intent-sim> --scenario swap --json)
  set_tests_properties(cli.sim_swap_json PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "\"all_reached\":true.*\"min_separation\":")
  add_test(NAME cli.sim_bad_arguments_exit_2
           COMMAND sh -c "$<TARGET_FILE:intent-sim> --scenario nowhere; test $? -eq 2")
  add_test(NAME cli.sim_missing_scenario_exit_2
           COMMAND sh -c "$<TARGET_FILE:intent-sim> --agents 5 2>&1 | grep -q -- --scenario && { $<TARGET_FILE:intent-sim> --agents 5; test $? -eq 2; }")
  add_test(NAME cli.sim_bad_count_exit_2
           COMMAND sh -c "$<TARGET_FILE:intent-sim> --scenario circle --agents -3; test $? -eq 2")
  set_tests_properties(cli.sim_bad_arguments_exit_2 cli.sim_missing_scenario_exit_2
                       cli.sim_bad_count_exit_2 PROPERTIES LABELS cli)

  # Tests on the real third-party data read it in place and skip, saying so, where it is not there.
  set(INTENT_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Third-party data sets (shared/data)")

  add_executable(intent_data_tests data/test_trajectories.cpp data/test_cameras.cpp data/test_frame_folder.cpp data/test_wildtrack.cpp data/test_opencv_xml.cpp data/test_inference_params.cpp data/test_goal_prior_json.cpp data/test_route_map_json.cpp
  data/test_uneven_arrival.cpp)
  find_package(OpenCV REQUIRED COMPONENTS imgcodecs)
  target_link_libraries(intent_data_tests PRIVATE intent_data opencv_imgcodecs GTest::gtest_main intent_warnings)
  # Inputs the fuzzers found, kept as regression tests (tests/fuzz/findings).
  target_compile_definitions(intent_data_tests PRIVATE INTENT_FUZZ_FINDINGS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/findings")
  gtest_discover_tests(intent_data_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS data ENVIRONMENT "INTENT_DATA_DIR=${INTENT_DATA_DIR}")

  add_test(NAME eval.goals_eth_ucy
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/eval_goals_eth_ucy.sh $<TARGET_FILE:intent-eval> ${INTENT_DATA_DIR})
  set_tests_properties(eval.goals_eth_ucy PROPERTIES LABELS "eval;data" SKIP_RETURN_CODE 77 TIMEOUT 300)
  add_test(NAME eval.fit_prior_eth_ucy
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/eval_fit_prior_eth_ucy.sh $<TARGET_FILE:intent-eval> ${INTENT_DATA_DIR})
  set_tests_properties(eval.fit_prior_eth_ucy PROPERTIES LABELS "eval;data;cli" SKIP_RETURN_CODE 77 TIMEOUT 120)
  add_test(NAME eval.paths_eth_ucy
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/eval_paths_eth_ucy.sh $<TARGET_FILE:intent-eval> ${INTENT_DATA_DIR})
  set_tests_properties(eval.paths_eth_ucy PROPERTIES LABELS "eval;data" SKIP_RETURN_CODE 77 TIMEOUT 120)
  add_test(NAME eval.tracking_wildtrack
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/eval_wildtrack.sh $<TARGET_FILE:intent-eval> ${INTENT_DATA_DIR})
  set_tests_properties(eval.tracking_wildtrack PROPERTIES LABELS "eval;data" SKIP_RETURN_CODE 77 TIMEOUT 60)
  add_test(NAME cli.eval_bad_arguments_exit_2
           COMMAND sh -c "$<TARGET_FILE:intent-eval> goals --data /nonexistent --discover-goals; test $? -eq 2")
  add_test(NAME cli.eval_bad_file_names_file_and_line
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/eval_bad_file.sh $<TARGET_FILE:intent-eval>)
  add_test(NAME cli.eval_tracking
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/eval_tracking.sh $<TARGET_FILE:intent-eval> ${INTENT_DATA_DIR})
  add_test(NAME eval.tracking_frames
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/eval_frames.sh $<TARGET_FILE:intent-eval> ${INTENT_DATA_DIR})
  set_tests_properties(eval.tracking_frames PROPERTIES LABELS "eval;data" SKIP_RETURN_CODE 77 TIMEOUT 120)
  # A 20 s live PETS session recorded by intentd, reprocessed, both scored (about 25 s).
  add_test(NAME eval.tracking_recording
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/eval_recording.sh $<TARGET_FILE:intentd> $<TARGET_FILE:intent-eval>
                   ${CMAKE_SOURCE_DIR}/server/sites/pets09_s2l1.json ${INTENT_DATA_DIR})
  set_tests_properties(eval.tracking_recording PROPERTIES LABELS "eval;data;recording" SKIP_RETURN_CODE 77 TIMEOUT 90)
  add_test(NAME cli.eval_csv_trajectories_with_goals
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/eval_goals_csv.sh $<TARGET_FILE:intent-eval>)
  set_tests_properties(cli.eval_tracking cli.eval_bad_arguments_exit_2 cli.eval_bad_file_names_file_and_line
                       cli.eval_csv_trajectories_with_goals PROPERTIES LABELS cli)

  add_subdirectory(bench)
endif()

if(NOT INTENT_CORE_TESTS_ONLY)
  find_package(nlohmann_json 3 REQUIRED)
  # Integration tests: the real intentd as a child process on an ephemeral loopback port, real
  # HTTP and WebSocket clients.
  add_executable(intent_server_tests server/server_process.cpp server/test_api.cpp server/test_stream.cpp
                 server/test_lifecycle.cpp server/test_hostile.cpp server/test_robots_api.cpp server/test_frames_site.cpp)
  target_link_libraries(intent_server_tests PRIVATE intent_client nlohmann_json::nlohmann_json GTest::gtest_main
                        intent_warnings)
  target_compile_definitions(intent_server_tests PRIVATE INTENTD_PATH="$<TARGET_FILE:intentd>"
                             INTENT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(intent_server_tests intentd)
  gtest_discover_tests(intent_server_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS server TIMEOUT 60 ENVIRONMENT "INTENT_DATA_DIR=${INTENT_DATA_DIR}")

  # The MCAP container alone (writer, reader, repair, CRCs).
  add_executable(intent_recording_tests recording/test_mcap.cpp)
  target_link_libraries(intent_recording_tests PRIVATE intent_mcap GTest::gtest_main intent_warnings)
  target_compile_definitions(intent_recording_tests PRIVATE INTENT_FUZZ_FINDINGS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/findings")
  gtest_discover_tests(intent_recording_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS recording)

  # The server's pieces in-process (site files, checks, pipeline determinism).
  add_executable(intent_server_unit_tests server/test_pipeline.cpp server/test_pipeline_dds.cpp server/test_tick_schedule.cpp
                 server/test_arrival_ticks.cpp recording/test_reprocess.cpp recording/test_recorded_arrivals.cpp
                 recording/test_recorder_commands.cpp server/test_site_inference_params.cpp
                 server/test_parallel_tick.cpp server/test_json_text.cpp server/test_robot_fleet.cpp
                 server/test_camera_config.cpp server/test_camera_rate.cpp)
  target_link_libraries(intent_server_unit_tests PRIVATE intent_server GTest::gtest_main intent_warnings)
  target_compile_definitions(intent_server_unit_tests PRIVATE INTENT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(intent_server_unit_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS server ENVIRONMENT "INTENT_DATA_DIR=${INTENT_DATA_DIR}")

  # The frames camera in-process (site checks; detections on PETS's frames when the data is there).
  add_executable(intent_frames_tests server/test_frames_camera.cpp)
  target_link_libraries(intent_frames_tests PRIVATE intent_server GTest::gtest_main intent_warnings)
  target_compile_definitions(intent_frames_tests PRIVATE INTENT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(intent_frames_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS server TIMEOUT 60 ENVIRONMENT "INTENT_DATA_DIR=${INTENT_DATA_DIR}")
endif()

# Python for the tests, chosen once: Debian's own interpreter first, because apt's python3-*
# packages (jsonschema, websockets, PyYAML) install where only /usr/bin/python3 sees them.
find_program(INTENT_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT INTENT_PYTHON)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    set(INTENT_PYTHON ${Python3_EXECUTABLE})
  endif()
endif()

if(NOT INTENT_CORE_TESTS_ONLY)
  if(INTENT_PYTHON)
    add_test(NAME server.contract_schemas
             COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/server/contract_test.py
                     $<TARGET_FILE:intentd> ${CMAKE_SOURCE_DIR})
    set_tests_properties(server.contract_schemas PROPERTIES LABELS "server;contract" SKIP_RETURN_CODE 77 TIMEOUT 60)
  endif()
endif()

if(NOT INTENT_CORE_TESTS_ONLY AND INTENT_PYTHON)
  add_test(NAME server.stream_encodings
           COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/server/stream_encodings_test.py
                   $<TARGET_FILE:intentd> ${CMAKE_SOURCE_DIR})
  set_tests_properties(server.stream_encodings PROPERTIES LABELS server SKIP_RETURN_CODE 77 TIMEOUT 60)
endif()

if(NOT INTENT_CORE_TESTS_ONLY AND INTENT_PYTHON)
  add_test(NAME server.goal_prior_served
           COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/server/goal_prior_served_test.py $<TARGET_FILE:intentd>)
  set_tests_properties(server.goal_prior_served PROPERTIES LABELS "server;inference" TIMEOUT 90)
  add_test(NAME server.route_map_served
           COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/server/route_map_served_test.py $<TARGET_FILE:intentd>)
  set_tests_properties(server.route_map_served PROPERTIES LABELS "server;inference" TIMEOUT 90)
  add_test(NAME server.learning_served
           COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/server/learning_served_test.py $<TARGET_FILE:intentd>)
  set_tests_properties(server.learning_served PROPERTIES LABELS "server;inference" TIMEOUT 90)
endif()

if(NOT INTENT_CORE_TESTS_ONLY)
  add_test(NAME cli.intentctl COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/intentctl.sh $<TARGET_FILE:intentd> $<TARGET_FILE:intentctl>)
  set_tests_properties(cli.intentctl PROPERTIES LABELS "cli;server" TIMEOUT 60)
endif()

if(NOT INTENT_CORE_TESTS_ONLY AND INTENT_PYTHON)
  add_test(NAME server.fuzz_requests
           COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/server/fuzz_requests.py $<TARGET_FILE:intentd> 5)
  set_tests_properties(server.fuzz_requests PROPERTIES LABELS server TIMEOUT 60)
endif()

# libFuzzer targets (tests/fuzz), a few seconds each: scripts/fuzz.sh builds them with clang in
# build/fuzz (a tree of their own: every library instrumented, ASan + UBSan) the first time.
# Off by default: the fuzz tree is a third full build (clang, every library instrumented), which
# would double the suite's time on two cores. scripts/fuzz.sh runs them without CTest.
option(INTENT_FUZZ_TESTS "Register the libFuzzer targets as CTest tests (builds build/fuzz with clang)" OFF)
find_program(INTENT_CLANGXX clang++)
if(INTENT_FUZZ_TESTS AND NOT INTENT_CORE_TESTS_ONLY AND NOT INTENT_FUZZ AND INTENT_CLANGXX)
  set(intent_fuzz_cmd ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh --build-dir ${CMAKE_BINARY_DIR}/fuzz)
  add_test(NAME fuzz.build COMMAND ${intent_fuzz_cmd} --build-only)
  set_tests_properties(fuzz.build PROPERTIES FIXTURES_SETUP fuzz_build LABELS fuzz TIMEOUT 1800 SKIP_RETURN_CODE 77)
  foreach(target api site subscription foxglove_request belief mcap_reader mcap_repair wildtrack_calibration goals_json goals_csv
                 trajectories_csv mot_detections keypoint_detections tsai_calibration pinhole_calibration obsmat mot3d)
    add_test(NAME fuzz.${target} COMMAND ${intent_fuzz_cmd} --seconds 3 --only ${target})
    set_tests_properties(fuzz.${target} PROPERTIES FIXTURES_REQUIRED fuzz_build LABELS fuzz TIMEOUT 120
                         SKIP_RETURN_CODE 77)
  endforeach()
endif()

if(NOT INTENT_CORE_TESTS_ONLY)
  # Python client, deployment files and docs, each checked against the real intentd or tools.
  add_subdirectory(python)
  add_subdirectory(transport)
  add_subdirectory(docker)
  add_subdirectory(docs)
  add_subdirectory(golden)
  add_subdirectory(layers)

  # DDS: the wire layout, and the processes talking to each other over loopback (they set
  # CYCLONEDDS_URI to tests/dds/cyclonedds-loopback.xml themselves).
  set(INTENT_DDS_URI "file://${CMAKE_CURRENT_SOURCE_DIR}/dds/cyclonedds-loopback.xml")
  add_executable(intent_dds_tests dds/test_wire.cpp dds/test_ownership.cpp)
  target_link_libraries(intent_dds_tests PRIVATE intent_dds GTest::gtest_main intent_warnings)
  gtest_discover_tests(intent_dds_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS dds TIMEOUT 30 ENVIRONMENT "CYCLONEDDS_URI=${INTENT_DDS_URI}")

  # The heap trimmer behind /metrics' intent_heap_* (what the soak found).
  add_executable(intent_heap_tests server/test_heap_trim.cpp)
  target_link_libraries(intent_heap_tests PRIVATE intent_server GTest::gtest_main intent_warnings)
  gtest_discover_tests(intent_heap_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS server TIMEOUT 30)

  # intent/site_goals between two servers of a site (the standby's goal set).
  add_executable(intent_dds_share_tests dds/test_site_goals_share.cpp)
  target_link_libraries(intent_dds_share_tests PRIVATE intent_server GTest::gtest_main intent_warnings)
  gtest_discover_tests(intent_dds_share_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS dds TIMEOUT 30 ENVIRONMENT "CYCLONEDDS_URI=${INTENT_DDS_URI}")

  # rt/intent/people, intents and people_poses of the real intentd, read by a Cyclone participant.
  add_executable(intent_ros2_topics_tests dds/test_ros2_topics.cpp server/server_process.cpp)
  target_link_libraries(intent_ros2_topics_tests PRIVATE intent_dds intent_client nlohmann_json::nlohmann_json
                        GTest::gtest_main intent_warnings)
  target_compile_definitions(intent_ros2_topics_tests PRIVATE INTENTD_PATH="$<TARGET_FILE:intentd>"
                             INTENT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(intent_ros2_topics_tests intentd)
  gtest_discover_tests(intent_ros2_topics_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS dds TIMEOUT 60 RESOURCE_LOCK dds_loopback
                       ENVIRONMENT "CYCLONEDDS_URI=${INTENT_DDS_URI}")

  # A DDS peer for the multi-process tests and docs/dds.md's measurements.
  add_executable(intent-dds-probe dds/dds_probe.cpp)
  target_link_libraries(intent-dds-probe PRIVATE intent_dds intent_warnings)

  add_test(NAME cli.youbot_sim_bad_arguments_exit_2
           COMMAND sh -c "$<TARGET_FILE:intent-youbot-sim> --x 1; test $? -eq 2 && $<TARGET_FILE:intent-youbot-sim> --name 'a b'; test $? -eq 2")
  add_test(NAME cli.camera_bad_arguments_exit_2
           COMMAND sh -c "$<TARGET_FILE:intent-camera> --view 4; test $? -eq 2 && $<TARGET_FILE:intent-camera> --pets /x; test $? -eq 2")
  add_test(NAME cli.camera_missing_file_exit_1
           COMMAND sh -c "$<TARGET_FILE:intent-camera> --pets /nonexistent --view 1 2>&1 | grep -q nonexistent; $<TARGET_FILE:intent-camera> --pets /nonexistent --view 1; test $? -eq 1")
  set_tests_properties(cli.youbot_sim_bad_arguments_exit_2 cli.camera_bad_arguments_exit_2 cli.camera_missing_file_exit_1
                       PROPERTIES LABELS "cli;dds")

  if(INTENT_PYTHON)
    # The ROS 2 package's .msg files, read by ROS 2's rosidl, against the DDS IDL intentd uses.
    add_test(NAME dds.ros2_msgs_match_idl
             COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/dds/ros2_msgs_check.py ${CMAKE_SOURCE_DIR})
    set_tests_properties(dds.ros2_msgs_match_idl PROPERTIES LABELS dds SKIP_RETURN_CODE 77 TIMEOUT 30)
    foreach(scenario camera robot hostile netns)
      add_test(NAME dds.multiprocess_${scenario}
               COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/dds/multiprocess_test.py
                       ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${CMAKE_SOURCE_DIR} ${INTENT_DATA_DIR} ${scenario})
      set_tests_properties(dds.multiprocess_${scenario} PROPERTIES LABELS "dds;server" SKIP_RETURN_CODE 77 TIMEOUT 150
                           RESOURCE_LOCK dds_loopback)
    endforeach()
    # Faults survived: a robot started on the floor's edge, the primary server killed under a hot standby.
    foreach(scenario floor_edge standby standby_dds)
      add_test(NAME dds.failover_${scenario}
               COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/dds/failover_test.py
                       ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${CMAKE_SOURCE_DIR} ${INTENT_DATA_DIR} ${scenario})
      set_tests_properties(dds.failover_${scenario} PROPERTIES LABELS "dds;server" SKIP_RETURN_CODE 77 TIMEOUT 150
                           RESOURCE_LOCK dds_loopback)
    endforeach()
    # DDS Security with a keystore from scripts/site-pki.sh: identities, permissions, tampering.
    add_test(NAME dds.security
             COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/dds/security_test.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                     ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/dds_security)
    set_tests_properties(dds.security PROPERTIES LABELS "dds;server" SKIP_RETURN_CODE 77 TIMEOUT 240
                         RESOURCE_LOCK dds_loopback)
    # A short live session scored (tests/bench/dds_session.py runs the long one): three camera
    # nodes at real time, intentd recording, the recording against --setup multi --frames.
    add_test(NAME dds.session_scored
             COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bench/dds_session.py
                     ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${CMAKE_SOURCE_DIR} ${INTENT_DATA_DIR}
                     --duration 20 --max-gap 5 --max-first-person 1.5)
    set_tests_properties(dds.session_scored PROPERTIES LABELS "dds;server;eval" SKIP_RETURN_CODE 77 TIMEOUT 90
                         RESOURCE_LOCK dds_loopback)
  endif()
endif()

# MCAP recordings read by an independent reader (@mcap/core, protobufjs from web/node_modules);
# skipped (77) where the npm packages are not installed.
if(NOT INTENT_CORE_TESTS_ONLY)
  find_program(NODE_EXECUTABLE node)
  if(NODE_EXECUTABLE)
    add_test(NAME mcap.read_by_mcap_core
             COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mcap/read_recording.mjs $<TARGET_FILE:intentd>
                     $<TARGET_FILE:intent-mcap> ${CMAKE_CURRENT_BINARY_DIR}/mcap)
    set_tests_properties(mcap.read_by_mcap_core PROPERTIES LABELS "recording;server" SKIP_RETURN_CODE 77 TIMEOUT 90)
    add_test(NAME mcap.replay_and_reprocess
             COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mcap/replay.mjs $<TARGET_FILE:intentd>
                     ${CMAKE_CURRENT_BINARY_DIR}/replay)
    set_tests_properties(mcap.replay_and_reprocess PROPERTIES LABELS "recording;server" SKIP_RETURN_CODE 77 TIMEOUT 90)
    add_test(NAME mcap.frames_camera_images
             COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mcap/frames_recording.mjs $<TARGET_FILE:intentd>
                     ${CMAKE_CURRENT_BINARY_DIR}/frames ${INTENT_DATA_DIR})
    set_tests_properties(mcap.frames_camera_images PROPERTIES LABELS "recording;server" SKIP_RETURN_CODE 77 TIMEOUT 60)
    # A DDS session (camera nodes, a robot) recorded with a goal change, then reprocessed twice.
    add_test(NAME mcap.dds_session_reprocess
             COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mcap/dds_recording.mjs ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                     ${CMAKE_CURRENT_BINARY_DIR}/dds_recording ${INTENT_DATA_DIR})
    set_tests_properties(mcap.dds_session_reprocess PROPERTIES LABELS "recording;server;dds" SKIP_RETURN_CODE 77 TIMEOUT 90
                         RESOURCE_LOCK dds_loopback)
    # WS /v1/foxglove read by @foxglove/ws-protocol's client against the real intentd.
    add_test(NAME foxglove.live_feed
             COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/live_feed.mjs $<TARGET_FILE:intentd>)
    set_tests_properties(foxglove.live_feed PROPERTIES LABELS "foxglove;server" SKIP_RETURN_CODE 77 TIMEOUT 90)
    # The in-page replay's modules (web/src/replay_*.js, recording_reader.js) in Node, no browser.
    add_test(NAME web.replay_modules
             COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/web/replay_modules.mjs $<TARGET_FILE:intentd>
                     ${CMAKE_CURRENT_BINARY_DIR}/web/modules)
    set_tests_properties(web.replay_modules PROPERTIES LABELS "web;server" SKIP_RETURN_CODE 77 TIMEOUT 60)
    # The dashboard in Debian's Chromium (playwright-core) and Firefox ESR (puppeteer-core over
    # WebDriver BiDi), one scenario (tests/web/dashboard_scenario.mjs); screenshots in
    # build/tests/web/<browser>/. One browser at a time: each is heavy for two cores and the
    # scenario measures replay rates against the wall clock.
    foreach(browser chromium firefox)
      add_test(NAME web.dashboard_${browser}
               COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/web/dashboard.mjs ${browser} $<TARGET_FILE:intentd>
                       ${CMAKE_CURRENT_BINARY_DIR}/web/${browser})
      set_tests_properties(web.dashboard_${browser} PROPERTIES LABELS "web;server" SKIP_RETURN_CODE 77 TIMEOUT 180
                           RESOURCE_LOCK browser)
    endforeach()
  endif()
endif()
