# Worker threads for the parallel parts of the core (ParallelFor implemented on a pool).
find_package(Threads REQUIRED)
add_library(intent_runtime src/thread_pool.cpp)
target_include_directories(intent_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(intent_runtime PUBLIC intent_core Threads::Threads PRIVATE intent_warnings)
