# Recording and playback: Foxglove Protobuf messages, the recorder, and the replay of a recorded
# session, in MCAP (libs/mcap).
find_package(Protobuf REQUIRED)

# Foxglove's message schemas, as the project's own .proto files (schemas/proto/foxglove: the ones
# the recorder writes and what they import), compiled with Debian's protoc. No npm package is
# needed to build; tests/mcap/foxglove_schemas.mjs checks them against @foxglove/schemas.
set(FOXGLOVE_PROTO_ROOT "${PROJECT_SOURCE_DIR}/schemas/proto")
file(GLOB FOXGLOVE_PROTOS CONFIGURE_DEPENDS "${FOXGLOVE_PROTO_ROOT}/foxglove/*.proto")
set(PROTO_GEN "${CMAKE_CURRENT_BINARY_DIR}/gen")
file(MAKE_DIRECTORY "${PROTO_GEN}")
set(FOXGLOVE_SOURCES)
foreach(proto ${FOXGLOVE_PROTOS})
  get_filename_component(stem "${proto}" NAME_WE)
  list(APPEND FOXGLOVE_SOURCES "${PROTO_GEN}/foxglove/${stem}.pb.cc")
endforeach()
set(FOXGLOVE_HEADERS ${FOXGLOVE_SOURCES})
list(TRANSFORM FOXGLOVE_HEADERS REPLACE "\\.pb\\.cc$" ".pb.h")
add_custom_command(
  OUTPUT ${FOXGLOVE_SOURCES} ${FOXGLOVE_HEADERS}
  COMMAND protobuf::protoc --cpp_out=${PROTO_GEN} -I ${FOXGLOVE_PROTO_ROOT} -I ${Protobuf_INCLUDE_DIRS} ${FOXGLOVE_PROTOS}
  DEPENDS ${FOXGLOVE_PROTOS}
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
