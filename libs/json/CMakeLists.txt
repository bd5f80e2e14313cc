# Checks of untrusted JSON (site files, request bodies, data files) that name the JSON Pointer of
# what they refuse. A leaf, like observability: the data readers and the server both use it.
find_package(nlohmann_json 3 REQUIRED)
add_library(intent_json src/json_check.cpp)
target_include_directories(intent_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(intent_json PUBLIC nlohmann_json::nlohmann_json PRIVATE intent_warnings)
