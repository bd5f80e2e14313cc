# Cyclone DDS transport: the IDL types (schemas/idl/, compiled by idlc into C) and the thin C++
# layer over Cyclone's C API that every DDS process here uses.
find_package(CycloneDDS REQUIRED)

# final extensibility: plain XCDR1, which is what ROS 2 (rmw_cyclonedds) puts on the wire.
idlc_generate(TARGET intent_dds_idl
              FILES ${PROJECT_SOURCE_DIR}/schemas/idl/belief.idl ${PROJECT_SOURCE_DIR}/schemas/idl/ros2_geometry.idl
                    ${PROJECT_SOURCE_DIR}/schemas/idl/standby.idl
                    ${PROJECT_SOURCE_DIR}/schemas/idl/intent_msgs.idl
              DEFAULT_EXTENSIBILITY final)

# DDS Security: Cyclone's plugins, which Debian's libddsc0debian ships outside the linker's path
# (Cyclone dlopens them by the path each participant's QoS names).
find_path(INTENT_DDS_SECURITY_LIB_DIR libdds_security_auth.so
          PATHS /usr/lib/x86_64-linux-gnu/libddsc0debian /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian
          DOC "Directory of Cyclone DDS's libdds_security_{auth,ac,crypto}.so")
if(NOT INTENT_DDS_SECURITY_LIB_DIR)
  message(FATAL_ERROR "Cyclone DDS's security plugins (libdds_security_auth.so) not found: apt-get install libddsc0debian")
endif()
find_package(OpenSSL REQUIRED)

add_library(intent_dds dds_entity.cpp belief_codec.cpp dds_security.cpp)
target_compile_definitions(intent_dds PRIVATE INTENT_DDS_SECURITY_LIB_DIR="${INTENT_DDS_SECURITY_LIB_DIR}")
target_include_directories(intent_dds PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(intent_dds PUBLIC intent_dds_idl intent_core CycloneDDS::ddsc PRIVATE OpenSSL::Crypto intent_warnings)

# intentd's side: remote cameras' beliefs into fusion, robots' poses in and commands out.
target_sources(intent_server PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/dds_bridge.cpp ${CMAKE_CURRENT_SOURCE_DIR}/failover.cpp
                                    ${CMAKE_CURRENT_SOURCE_DIR}/robot_plans.cpp ${CMAKE_CURRENT_SOURCE_DIR}/site_goals_share.cpp)
# People and intents on ROS 2 topics (rt/intent/people, rt/intent/intents, rt/intent/people_poses).
target_sources(intent_server PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/people_publisher.cpp)
target_link_libraries(intent_server PUBLIC intent_dds)
