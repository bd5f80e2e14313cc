find_package(Threads REQUIRED)

add_library(intent_runtime runtime/thread_pool.cpp)
target_include_directories(intent_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(intent_runtime PUBLIC intent_core Threads::Threads PRIVATE intent_warnings)

# Readers for third-party data files (trajectories, goals); errors name file and line.
find_package(nlohmann_json 3 REQUIRED)
add_library(intent_data data/trajectories.cpp data/goals_json.cpp data/mot_files.cpp data/calibration.cpp data/detections.cpp data/json_file.cpp data/parse_number.cpp
  data/frame_folder.cpp data/wildtrack.cpp)
target_include_directories(intent_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# imgcodecs only here, where frames are read from files; calib3d for WILDTRACK's FileStorage XML
# calibrations (Rodrigues).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs calib3d)
target_link_libraries(intent_data PUBLIC intent_core opencv_core PRIVATE opencv_imgcodecs opencv_calib3d nlohmann_json::nlohmann_json intent_warnings)
