# Cyclone DDS transport: the IDL types (schemas/idl/, compiled by idlc into C) and the thin C++
# layer over Cyclone's C API that every DDS process here uses (the generated headers: belief.h, ...).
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

add_library(intent_dds src/dds_entity.cpp src/belief_codec.cpp src/dds_security.cpp)
target_compile_definitions(intent_dds PRIVATE INTENT_DDS_SECURITY_LIB_DIR="${INTENT_DDS_SECURITY_LIB_DIR}")
target_include_directories(intent_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(intent_dds PUBLIC intent_dds_idl intent_core CycloneDDS::ddsc PRIVATE OpenSSL::Crypto intent_warnings)
