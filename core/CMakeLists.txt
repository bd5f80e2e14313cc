# Algorithms only: no I/O, no threads of their own, no wall clock.
add_library(intent_core
  motion/kd_tree.cpp
  motion/velocity_obstacle.cpp
  motion/velocity_selection.cpp
  motion/hrvo_decision.cpp
  motion/hrvo_simulator.cpp
  inference/goal_set.cpp
  inference/goal_discovery.cpp
  inference/motion_fit.cpp
  inference/goal_inference.cpp
  inference/goal_prior.cpp
  inference/route_map.cpp
  inference/cone_horizon.cpp
  inference/inference_stage.cpp
  inference/prediction.cpp
  eval/goal_evaluation.cpp
  eval/goal_scores.cpp
  eval/goal_fit.cpp
  eval/path_evaluation.cpp
  metrics/hungarian.cpp
  metrics/annotated_identities.cpp
  metrics/clear_mot.cpp
  metrics/error_breakdown.cpp
  metrics/nearest_pairs.cpp
  vision/camera.cpp
  vision/tsai_camera.cpp
  vision/pinhole_camera.cpp
  vision/foot_uncertainty.cpp
  vision/person_size.cpp
  vision/background_detector.cpp
  vision/colour_histogram.cpp
  tracking/kalman_tracker.cpp
  tracking/cv_kalman.cpp
  tracking/neighbourhood.cpp
  tracking/appearance.cpp
  tracking/kclusterize.cpp
  tracking/local_tracker.cpp
  tracking/seeded_clusters.cpp
  tracking/one_per_detection.cpp
  tracking/track_book.cpp
  tracking/global_fusion.cpp
  tracking/global_fusion_gate.cpp
  tracking/global_fusion_merge.cpp
  tracking/camera_clock.cpp
  tracking/multi_camera_tracker.cpp
  tracking/belief_check.cpp
  planning/robot_planner.cpp
  planning/goal_plan.cpp
  planning/floor_guard.cpp
  sim/scenarios.cpp
  sim/run_summary.cpp
  sim/demo_world.cpp
  sim/simulated_camera.cpp
)
target_include_directories(intent_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# OpenCV for image algorithms (MOG2, morphology, components, colour): no imgcodecs here, core
# reads no files. Its headers are SYSTEM (imported targets), so our -Werror does not apply.
find_package(OpenCV REQUIRED COMPONENTS core imgproc video)
target_link_libraries(intent_core PUBLIC opencv_core PRIVATE opencv_imgproc opencv_video intent_warnings)
