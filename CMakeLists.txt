cmake_minimum_required(VERSION 3.25)
project(seatsim VERSION 0.1.0 DESCRIPTION "Aircraft seat and occupant crash simulation" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SEATSIM_BUILD_TESTS "Build the test suite" ON)
option(SEATSIM_BUILD_BENCH "Build the benchmarks" ON)
option(SEATSIM_WITH_OSMESA "Render frames with OSMesa when it is installed" ON)
option(SEATSIM_FUZZ "Build the libFuzzer targets fuzz/ (clang; instruments everything, see scripts/fuzz.sh)" OFF)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(SeatsimDependencies)
include(SeatsimModule)

if(SEATSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SEATSIM_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage feedback for libFuzzer and the sanitizers in every library the targets link.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
                      -Wno-unknown-warning-option)  # the modules pass gcc-only -Wno-restrict
  add_link_options(-fsanitize=address,undefined)
endif()

configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/seatsim/version.h @ONLY)

add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(report)
add_subdirectory(study_report)
add_subdirectory(app)
add_subdirectory(tools)

if(SEATSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SEATSIM_BUILD_TESTS OR SEATSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
if(SEATSIM_BUILD_BENCH AND benchmark_FOUND)
  add_subdirectory(bench)
endif()
