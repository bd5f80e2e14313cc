cmake_minimum_required(VERSION 3.25)
# C as well as C++: Cyclone DDS's generated types are C.
project(intent VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(INTENT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(INTENT_CORE_TESTS_ONLY "Build only core and its unit tests (the sanitizer pass)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Release keeps assertions: a broken invariant must stop the program, not go on silently.
foreach(lang C CXX)
  foreach(config RELEASE RELWITHDEBINFO MINSIZEREL)
    string(REGEX REPLACE "(^| )[/-]DNDEBUG( |$)" " " CMAKE_${lang}_FLAGS_${config}
                         "${CMAKE_${lang}_FLAGS_${config}}")
  endforeach()
endforeach()

# Bitwise-reproducible floating point in every build type: no fused multiply-add contraction,
# no -march=native, no fast-math. -fno-trapping-math changes no result (we never read FP
# exception flags); it lets the compiler vectorise branch-free loops over doubles.
add_compile_options(-ffp-contract=off -fno-trapping-math)

# libFuzzer targets (tests/fuzz, scripts/fuzz.sh): clang, every library instrumented for coverage
# and checked by ASan and UBSan; a build tree of its own.
option(INTENT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; scripts/fuzz.sh)" OFF)
if(INTENT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=address,undefined)
endif()

if(INTENT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Project code only: warnings are errors. Third-party headers come in as SYSTEM.
add_library(intent_warnings INTERFACE)
target_compile_options(intent_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)
if(INTENT_FUZZ)
  # The fuzz tree is clang's: its warnings are g++'s business in the main build, not a reason
  # to stop fuzzing.
  target_compile_options(intent_warnings INTERFACE -Wno-error)
endif()

add_subdirectory(core)
if(NOT INTENT_CORE_TESTS_ONLY)
  add_subdirectory(libs)
  add_subdirectory(server)
  add_subdirectory(clients)
endif()

if(INTENT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
