find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The service: site configuration, the pipeline, the HTTP/WebSocket API. Boost.Beast and Asio
# are header-only (Boost 1.74); they come in as SYSTEM headers so -Werror applies to our code only.
find_package(Boost 1.74 REQUIRED)
# TLS for HTTPS/WSS (intentd --tls-cert/--tls-key): Asio SSL over Debian's OpenSSL 3.
find_package(OpenSSL REQUIRED)
add_library(intent_server
  site/site_config.cpp
  site/camera_config.cpp
  site/site_region.cpp
  site/site_network.cpp
  site/site_inference_params.cpp
  site/demo_site.cpp
  site/replay_loader.cpp
  robots/pose_velocity.cpp
  robots/robot_fleet.cpp
  pipeline/pipeline.cpp
  pipeline/robots_tick.cpp
  pipeline/inference_tick.cpp
  pipeline/snapshot_build.cpp
  pipeline/tick_arrivals.cpp
  cameras/frames_camera.cpp
  cameras/camera_sources.cpp
  snapshot/snapshot_json.cpp
  runner/pipeline_runner.cpp
  runner/tick_schedule.cpp
  app/service.cpp
  app/tls_setup.cpp
  http/api.cpp
  http/robots_api.cpp
  http/openapi.cpp
  http/stream_hub.cpp
  http/subscription.cpp
  http/stream_options.cpp
  http/compact_stream.cpp
  http/ws_session.cpp
  http/http_session.cpp
  http/listener.cpp
  http/static_files.cpp
  app/playback.cpp
  recording/recording_control.cpp
  http/prometheus_text.cpp
  http/recordings_route.cpp
)
target_include_directories(intent_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(intent_server SYSTEM PUBLIC ${Boost_INCLUDE_DIRS})
# imgcodecs for the frames camera, which decodes the JPEG bytes it also hands to the recorder.
target_link_libraries(intent_server PUBLIC intent_core intent_runtime intent_data intent_json intent_observability nlohmann_json::nlohmann_json Threads::Threads
                      OpenSSL::SSL OpenSSL::Crypto
                      PRIVATE opencv_imgcodecs intent_warnings)

add_subdirectory(dds)
add_subdirectory(recording)
# WS /v1/foxglove, the Foxglove WebSocket protocol: the recording's channels, live.
target_sources(intent_server PRIVATE http/foxglove_protocol.cpp http/foxglove_hub.cpp http/foxglove_session.cpp)

add_executable(intentd intentd/main.cpp)
target_link_libraries(intentd PRIVATE intent_server intent_cli intent_warnings)
# The dashboard is served from the source tree unless --web says otherwise; an installed image
# sets where its copy is (docker/Dockerfile: /opt/intent/web).
set(INTENT_WEB_DIR "${PROJECT_SOURCE_DIR}/web" CACHE PATH "intentd's default --web folder")
target_compile_definitions(intentd PRIVATE INTENT_WEB_DIR="${INTENT_WEB_DIR}")

