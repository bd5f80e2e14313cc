# Recording and playback: Foxglove Protobuf messages, the recorder, and the replay of a recorded
# session, in MCAP (libs/mcap).
find_package(Protobuf REQUIRED)

# Foxglove's .proto files come from the npm package @foxglove/schemas (web/node_modules, installed
# by scripts/setup.sh), copied into the build tree and compiled with Debian's protoc.
set(FOXGLOVE_PROTO_SRC "${PROJECT_SOURCE_DIR}/web/node_modules/@foxglove/schemas/schemas/proto/foxglove")
if(NOT EXISTS "${FOXGLOVE_PROTO_SRC}/FrameTransform.proto")
  message(FATAL_ERROR "Foxglove .proto files not found in ${FOXGLOVE_PROTO_SRC}: run scripts/setup.sh "
                      "(it runs npm ci in web/)")
endif()
file(GLOB FOXGLOVE_PROTOS RELATIVE "${FOXGLOVE_PROTO_SRC}" "${FOXGLOVE_PROTO_SRC}/*.proto")
set(PROTO_ROOT "${CMAKE_CURRENT_BINARY_DIR}/proto")
set(PROTO_GEN "${CMAKE_CURRENT_BINARY_DIR}/gen")
file(MAKE_DIRECTORY "${PROTO_ROOT}/foxglove" "${PROTO_GEN}")
set(FOXGLOVE_SOURCES)
set(FOXGLOVE_PROTO_COPIES)
foreach(proto ${FOXGLOVE_PROTOS})
  configure_file("${FOXGLOVE_PROTO_SRC}/${proto}" "${PROTO_ROOT}/foxglove/${proto}" COPYONLY)
  list(APPEND FOXGLOVE_PROTO_COPIES "${PROTO_ROOT}/foxglove/${proto}")
  string(REPLACE ".proto" "" stem "${proto}")
  list(APPEND FOXGLOVE_SOURCES "${PROTO_GEN}/foxglove/${stem}.pb.cc")
endforeach()
set(FOXGLOVE_HEADERS ${FOXGLOVE_SOURCES})
list(TRANSFORM FOXGLOVE_HEADERS REPLACE "\\.pb\\.cc$" ".pb.h")
add_custom_command(
  OUTPUT ${FOXGLOVE_SOURCES} ${FOXGLOVE_HEADERS}
  COMMAND protobuf::protoc --cpp_out=${PROTO_GEN} -I ${PROTO_ROOT} -I ${Protobuf_INCLUDE_DIRS} ${FOXGLOVE_PROTO_COPIES}
  DEPENDS ${FOXGLOVE_PROTO_COPIES}
  COMMENT "protoc: Foxglove schemas")
add_library(intent_foxglove_proto STATIC ${FOXGLOVE_SOURCES})
target_include_directories(intent_foxglove_proto SYSTEM PUBLIC ${PROTO_GEN})
target_link_libraries(intent_foxglove_proto PUBLIC protobuf::libprotobuf)

# The channel schemas that live in schemas/ (the contract the tests validate against) are
# compiled in, so that a recording stores exactly that text; a change to them re-runs CMake.
set(INTENT_SCHEMA_DIR "${PROJECT_SOURCE_DIR}/schemas")
file(READ "${INTENT_SCHEMA_DIR}/recording_inputs.schema.json" INTENT_INPUTS_SCHEMA)
file(READ "${INTENT_SCHEMA_DIR}/recording_commands.schema.json" INTENT_COMMANDS_SCHEMA)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${INTENT_SCHEMA_DIR}/recording_inputs.schema.json"
                                                               "${INTENT_SCHEMA_DIR}/recording_commands.schema.json")
set(INTENT_SCHEMA_GEN "${CMAKE_CURRENT_BINARY_DIR}/gen_schemas")
configure_file(channel_schemas.h.in "${INTENT_SCHEMA_GEN}/recording/channel_schemas.h" @ONLY)

# The recorder and the replay work on the pipeline's types, so they are part of intent_server
# (added from here to keep server/CMakeLists.txt's own list untouched).
target_sources(intent_server PRIVATE foxglove_messages.cpp camera_messages.cpp session_record.cpp session_channels.cpp
                                     session_messages.cpp recorder.cpp
                                     replay_session.cpp)
target_link_libraries(intent_server PUBLIC intent_mcap PRIVATE intent_foxglove_proto)
target_include_directories(intent_server PRIVATE "${INTENT_SCHEMA_GEN}")
