add_executable(intent-sim sim/intent_sim.cpp)
target_link_libraries(intent-sim PRIVATE intent_core intent_runtime intent_cli intent_warnings)

find_package(nlohmann_json 3 REQUIRED)
add_executable(intent-eval eval/intent_eval.cpp eval/tracking_eval.cpp eval/seed_summary.cpp eval/pets_eval.cpp eval/pets_sources.cpp eval/wildtrack_eval.cpp eval/recording_eval.cpp
  eval/goals_eval.cpp eval/goals_report.cpp eval/goal_scenes.cpp eval/paths_eval.cpp
  eval/prior_fit.cpp eval/route_fit.cpp eval/shipped_params.cpp)
target_link_libraries(intent-eval PRIVATE intent_core intent_data intent_mcap intent_cli nlohmann_json::nlohmann_json intent_warnings)

add_executable(intentctl ctl/intentctl.cpp)
target_link_libraries(intentctl PRIVATE intent_client intent_cli nlohmann_json::nlohmann_json intent_warnings)

# DDS processes: a simulated YouBot and a camera node (clients/README.md).
add_executable(intent-youbot-sim youbot_sim/intent_youbot_sim.cpp)
target_include_directories(intent-youbot-sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(intent-youbot-sim PRIVATE intent_dds intent_core intent_cli intent_warnings)
add_executable(intent-camera camera/intent_camera.cpp)
target_include_directories(intent-camera PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(intent-camera PRIVATE intent_dds intent_data intent_core intent_cli intent_warnings)

# intent-mcap: info, check and repair of MCAP files (the container library alone).
add_executable(intent-mcap mcap/intent_mcap_main.cpp)
target_link_libraries(intent-mcap PRIVATE intent_mcap intent_cli intent_warnings)
