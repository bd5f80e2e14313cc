add_executable(intent-sim sim/intent_sim.cpp)
target_link_libraries(intent-sim PRIVATE intent_core intent_runtime intent_warnings)

find_package(nlohmann_json 3 REQUIRED)
add_executable(intent-eval eval/intent_eval.cpp eval/pets_sources.cpp eval/wildtrack_eval.cpp)
target_link_libraries(intent-eval PRIVATE intent_core intent_data nlohmann_json::nlohmann_json intent_warnings)

add_executable(intentctl ctl/intentctl.cpp)
target_link_libraries(intentctl PRIVATE intent_client nlohmann_json::nlohmann_json intent_warnings)
