# Blocking HTTP/WebSocket client for intentctl and the integration tests. Boost.Beast and Asio
# are header-only (Boost 1.74); SYSTEM headers so that -Werror applies to our code only.
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
add_library(intent_client src/http_client.cpp)
target_include_directories(intent_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(intent_client SYSTEM PUBLIC ${Boost_INCLUDE_DIRS})
target_link_libraries(intent_client PUBLIC Threads::Threads PRIVATE intent_warnings)
