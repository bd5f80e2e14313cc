# The MCAP container alone (hand-written, spec-exact, zstd chunks): no protobuf, no pipeline
# (intent-mcap and the format tests need only this).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
add_library(intent_mcap src/crc32.cpp src/mcap_records.cpp src/mcap_writer.cpp src/mcap_reader.cpp)
target_include_directories(intent_mcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(intent_mcap PUBLIC PkgConfig::ZSTD PRIVATE intent_warnings)
