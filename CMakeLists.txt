# trackbed — heavy-haul train / track / subgrade coupled dynamics.
cmake_minimum_required(VERSION 3.22)
project(trackbed VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Debian's Simbody 3.7 is built without NDEBUG, and SimTKcommon/internal/StateImpl.h changes
# the layout of its cache entries with NDEBUG: a translation unit that includes Simbody with
# NDEBUG defined corrupts the State (realizeTopology crashes). So NDEBUG stays undefined in
# every configuration, and EIGEN_NO_DEBUG keeps Eigen's own checks out of optimised builds.
foreach(config RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${config} "${CMAKE_CXX_FLAGS_${config}}")
endforeach()
add_compile_definitions($<$<NOT:$<CONFIG:Debug>>:EIGEN_NO_DEBUG>)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(TRACKBED_BUILD_TESTS "Build the test suite" ON)
option(TRACKBED_BUILD_BENCH "Build the benchmarks" ON)
option(TRACKBED_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(TRACKBED_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(TrackbedDependencies)
include(TrackbedPlugin)
include(GNUInstallDirs)

# Where the built tree keeps plugins, so the host finds them without installing.
set(TRACKBED_BUILD_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins")
set(TRACKBED_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(common)
add_subdirectory(contact)
add_subdirectory(track)
add_subdirectory(vehicles)
add_subdirectory(framework)
add_subdirectory(plugins)
add_subdirectory(scenarios)

if(TRACKBED_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TRACKBED_BUILD_BENCH)
  add_subdirectory(bench)
endif()
option(TRACKBED_BUILD_FUZZERS "Build the libFuzzer targets (clang)" OFF)
if(TRACKBED_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

include(TrackbedInstall)
