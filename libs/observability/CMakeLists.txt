# One line per event on stderr, and the HTTP side's counters and latency histograms.
add_library(intent_observability src/log.cpp src/metrics.cpp)
target_include_directories(intent_observability PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(intent_observability PRIVATE intent_warnings)
