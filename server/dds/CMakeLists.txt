# intentd's side: remote cameras' beliefs into fusion, robots' poses in and commands out.
target_sources(intent_server PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/dds_bridge.cpp ${CMAKE_CURRENT_SOURCE_DIR}/failover.cpp
                                    ${CMAKE_CURRENT_SOURCE_DIR}/robot_plans.cpp ${CMAKE_CURRENT_SOURCE_DIR}/site_goals_share.cpp)
# People and intents on ROS 2 topics (rt/intent/people, rt/intent/intents, rt/intent/people_poses).
target_sources(intent_server PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/people_publisher.cpp)
target_link_libraries(intent_server PUBLIC intent_dds)
