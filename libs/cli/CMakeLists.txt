# Every program's command line: CLI11 (Debian's libcli11-dev, header-only) with what the
# programs here add to it (finite numbers, exit code 2 on a bad command line).
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
add_library(intent_cli INTERFACE)
target_include_directories(intent_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(intent_cli SYSTEM INTERFACE ${CLI11_INCLUDE_DIR})
target_link_libraries(intent_cli INTERFACE intent_core)
