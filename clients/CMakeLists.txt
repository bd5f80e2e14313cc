add_executable(intent-sim sim/intent_sim.cpp)
target_link_libraries(intent-sim PRIVATE intent_core intent_runtime intent_warnings)
