# libFuzzer targets (clang only, with ASan and UBSan): configured by scripts/fuzz.sh in its own
# build tree with -DINTENT_FUZZ=ON, where every library is compiled with coverage
# instrumentation (-fsanitize=fuzzer-no-link). Seed corpora: tests/fuzz/corpus/<target>/.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "INTENT_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++): libFuzzer is clang's")
endif()

set(intent_fuzz_targets)
function(intent_fuzz_target name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN} intent_warnings)
  set(intent_fuzz_targets ${intent_fuzz_targets} ${name} PARENT_SCOPE)
endfunction()

# The site file's and the stream subscription's parsers, without the rest of the server: its
# Boost.Beast sessions take most of an hour to compile under ASan on two loaded cores, and these
# two targets reach none of it.
find_package(nlohmann_json 3 REQUIRED)
set(server_dir ${PROJECT_SOURCE_DIR}/server)
add_library(intent_fuzz_parsers STATIC ${server_dir}/site/site_config.cpp ${server_dir}/site/camera_config.cpp ${server_dir}/site/site_region.cpp
            ${server_dir}/site/site_inference_params.cpp ${server_dir}/site/site_network.cpp ${server_dir}/site/demo_site.cpp ${server_dir}/http/subscription.cpp)
target_include_directories(intent_fuzz_parsers PUBLIC ${server_dir})
target_link_libraries(intent_fuzz_parsers PUBLIC intent_core intent_data intent_dds intent_json nlohmann_json::nlohmann_json)

# fuzz_api: intent_server without its sockets. Api (http/api.h) is plain function calls; the
# Beast/Asio sessions, the listener and the service that wires them are the only translation
# units that reach Beast, and one of them alone compiled for 19 minutes under clang+ASan on the
# shared two-core machine. The list is intent_server's own, as server/ declares it, minus those
# (and the DDS bridge, below),
# so a source added there is fuzzed here without anyone touching this file.
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)
get_target_property(server_sources intent_server SOURCES)
get_target_property(server_source_dir intent_server SOURCE_DIR)
list(FILTER server_sources EXCLUDE REGEX "(http_session|ws_session|foxglove_session|foxglove_hub|listener|service|tls_setup)\\.cpp$")
# The DDS bridge is the robots' transport, which Api reaches through RobotControl only (fuzz_api
# gives it a stand-in); clang 14 also refuses its lambdas' captures of structured bindings.
list(FILTER server_sources EXCLUDE REGEX "/server/dds/")
list(TRANSFORM server_sources PREPEND "${server_source_dir}/" REGEX "^[^/]")
get_target_property(server_includes intent_server INCLUDE_DIRECTORIES)
get_target_property(server_libraries intent_server LINK_LIBRARIES)
add_library(intent_fuzz_server STATIC ${server_sources})
target_include_directories(intent_fuzz_server PUBLIC ${server_includes})
target_link_libraries(intent_fuzz_server PUBLIC ${server_libraries})
intent_fuzz_target(fuzz_api fuzz_api.cpp intent_fuzz_server)
intent_fuzz_target(fuzz_foxglove_request fuzz_foxglove_request.cpp intent_fuzz_server)
intent_fuzz_target(fuzz_site fuzz_site.cpp intent_fuzz_parsers)
intent_fuzz_target(fuzz_subscription fuzz_subscription.cpp intent_fuzz_parsers)
intent_fuzz_target(fuzz_belief fuzz_belief.cpp intent_dds)
intent_fuzz_target(fuzz_mcap_reader fuzz_mcap.cpp intent_mcap)
intent_fuzz_target(fuzz_mcap_repair fuzz_mcap.cpp intent_mcap)
target_compile_definitions(fuzz_mcap_repair PRIVATE INTENT_FUZZ_MCAP_REPAIR=1)
intent_fuzz_target(fuzz_wildtrack_calibration fuzz_wildtrack_calibration.cpp intent_data)
set(reader_index 1)
foreach(reader goals_json goals_csv trajectories_csv mot_detections keypoint_detections tsai_calibration
               pinhole_calibration obsmat mot3d)
  intent_fuzz_target(fuzz_${reader} fuzz_data_files.cpp intent_data)
  target_compile_definitions(fuzz_${reader} PRIVATE INTENT_FUZZ_READER=${reader_index})
  math(EXPR reader_index "${reader_index} + 1")
endforeach()

add_custom_target(fuzz_all DEPENDS ${intent_fuzz_targets})
