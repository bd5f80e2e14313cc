# One line per event on stderr, the HTTP side's counters and latency histograms, and the C heap's
# figures with the trimmer that gives freed memory back (a timer on the service's Asio loop:
# Boost.Asio is header-only, its headers SYSTEM).
find_package(Boost 1.74 REQUIRED)
add_library(intent_observability src/log.cpp src/metrics.cpp src/memory_metrics.cpp)
target_include_directories(intent_observability PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(intent_observability SYSTEM PUBLIC ${Boost_INCLUDE_DIRS})
target_link_libraries(intent_observability PRIVATE intent_warnings)
