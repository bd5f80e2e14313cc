# Readers for third-party data files (trajectories, goals); errors name file and line.
find_package(nlohmann_json 3 REQUIRED)
add_library(intent_data src/trajectories.cpp src/goals_json.cpp src/mot_files.cpp src/calibration.cpp src/detections.cpp
  src/json_file.cpp src/parse_number.cpp src/frame_folder.cpp src/wildtrack.cpp src/opencv_xml.cpp src/inference_params_json.cpp
  src/goal_prior_json.cpp src/route_map_json.cpp)
target_include_directories(intent_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# imgcodecs only here, where frames are read from files; calib3d for WILDTRACK's rotations
# (Rodrigues); tinyxml2 for its OpenCV-format XML calibrations (opencv_xml.h says why not
# cv::FileStorage).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs calib3d)
find_package(tinyxml2 REQUIRED)
target_link_libraries(intent_data PUBLIC intent_core intent_json opencv_core PRIVATE opencv_imgcodecs opencv_calib3d tinyxml2::tinyxml2
                      nlohmann_json::nlohmann_json intent_warnings)
