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

# One set of warnings for every target of the tree (libraries, plugins, programs, tests,
# benchmarks): each links trackbed_warnings PRIVATE (trackbed_add_library, trackbed_add_plugin,
# trackbed_add_gtest do it). Third-party headers come in as system headers and are not
# warned about. scripts/test.sh, and so CI, builds with TRACKBED_WERROR=ON.
option(TRACKBED_WERROR "Treat compiler warnings as errors" OFF)
add_library(trackbed_warnings INTERFACE)
target_compile_options(trackbed_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${TRACKBED_WERROR}>:-Werror>)

# trackbed_add_library(NAME SOURCES…): one of trackbed's shared libraries (common, contact,
# track, vehicles, framework), linked once into the program and by each plugin that uses it.
# Users include "<folder>/<file>.h" from the source root (installed: include/trackbed).
# Installed side by side in <libdir>, the libraries find each other through RUNPATH $ORIGIN;
# in the build tree CMake's build RPATH names the build folders.
function(trackbed_add_library NAME)
  add_library(${NAME} SHARED ${ARGN})
  target_include_directories(${NAME} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/trackbed>)
  target_link_libraries(${NAME} PRIVATE trackbed_warnings)
  set_target_properties(${NAME} PROPERTIES INSTALL_RPATH "$ORIGIN")
endfunction()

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
# The Python module `trackbed` (docs/python.md), when pybind11 and Python's headers are found.
add_subdirectory(python)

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
