find_package(Threads REQUIRED)

add_library(intent_runtime runtime/thread_pool.cpp)
target_include_directories(intent_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(intent_runtime PUBLIC intent_core Threads::Threads PRIVATE intent_warnings)

# Readers for third-party data files (trajectories, goals); errors name file and line.
find_package(nlohmann_json 3 REQUIRED)
add_library(intent_data data/trajectories.cpp data/goals_json.cpp data/mot_files.cpp data/calibration.cpp data/detections.cpp data/json_file.cpp data/parse_number.cpp
  data/wildtrack.cpp)
target_include_directories(intent_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# OpenCV only to read WILDTRACK's FileStorage XML calibrations (and Rodrigues); private, so
# nothing else depends on it.
find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d)
target_link_libraries(intent_data PUBLIC intent_core PRIVATE nlohmann_json::nlohmann_json opencv_core opencv_calib3d intent_warnings)
