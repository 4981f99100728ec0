# trackbed_framework: plugin host, scenario API, run loop, probes, output writers, the facts
# `describe` reports (describe/).
# trackbed: the command line.
file(GLOB FRAMEWORK_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/plugin/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/run/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/describe/*.cpp)
trackbed_add_library(trackbed_framework ${FRAMEWORK_SOURCES})
# PUBLIC: what a plugin's build needs from the plugin API (InputError, the build tag's Eigen
# version, JSON). The domain libraries and Simbody are the framework's own business: a
# plugin that uses one links it itself, so a scenario plugin links neither Simbody nor CHOLMOD.
target_link_libraries(trackbed_framework
  PUBLIC trackbed_common Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE trackbed_vehicles trackbed_track trackbed_contact SimTKsimbody SimTKmath SimTKcommon
          ${CMAKE_DL_LIBS})
if(HDF5_FOUND)
  target_compile_definitions(trackbed_framework PRIVATE TRACKBED_HAVE_HDF5 ${HDF5_C_DEFINITIONS})
  target_include_directories(trackbed_framework SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
  target_link_libraries(trackbed_framework PRIVATE ${HDF5_C_LIBRARIES})
endif()
# The plugin API names Simbody's types (framework/api/track_coupling.h includes
# <SimTKsimbody.h>), so Simbody's headers are part of the interface; its libraries are linked
# by the plugins that call Simbody, not by every plugin.
target_include_directories(trackbed_framework SYSTEM PUBLIC
  $<TARGET_PROPERTY:SimTKcommon,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(trackbed_framework PUBLIC
  TRACKBED_VERSION="${PROJECT_VERSION}"
  PRIVATE
  TRACKBED_BUILD_PLUGIN_DIR="${TRACKBED_BUILD_PLUGIN_DIR}"
  TRACKBED_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/trackbed/plugins"
  TRACKBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The plugin API version: generated from framework/api/*.h whenever one of them changes.
include(TrackbedApiVersion)
file(GLOB API_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/api/*.h)
trackbed_add_api_version(TARGET trackbed_api_version API_DIR ${CMAKE_CURRENT_SOURCE_DIR}/api
  OUTPUT ${TRACKBED_API_VERSION_HEADER} DEPENDS ${API_HEADERS})
add_dependencies(trackbed_framework trackbed_api_version)
target_include_directories(trackbed_framework PUBLIC
  $<BUILD_INTERFACE:${TRACKBED_GENERATED_INCLUDE_DIR}>)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(trackbed ${CLI_SOURCES})
target_include_directories(trackbed SYSTEM PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(trackbed PRIVATE trackbed_framework trackbed_vehicles trackbed_track
  trackbed_contact trackbed_warnings)
set_target_properties(trackbed PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

# Consumers (plugins built in or out of tree) must see Simbody's headers as trackbed does:
# NDEBUG undefined (see the top-level CMakeLists.txt), Eigen's checks off.
target_compile_options(trackbed_framework INTERFACE -UNDEBUG)
target_compile_definitions(trackbed_framework INTERFACE EIGEN_NO_DEBUG)

# Distributed sweeps: `mpirun -n N trackbed run …` shares a sweep's cases among the ranks
# (framework/mpi/, docs/cluster.md). Optional: without MPI the build goes on and `trackbed run`
# refuses to be started by an MPI launcher with several processes.
option(TRACKBED_MPI "Build the MPI task farm of `trackbed run` when MPI is found" ON)
if(TRACKBED_MPI)
  set(MPI_CXX_SKIP_MPICXX ON) # MPI's C API only; its deprecated C++ bindings are not used
  find_package(MPI COMPONENTS CXX)
endif()
if(TRACKBED_MPI AND MPI_CXX_FOUND)
  file(GLOB MPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*.cpp)
  add_library(trackbed_mpi STATIC ${MPI_SOURCES})
  target_link_libraries(trackbed_mpi PUBLIC trackbed_framework MPI::MPI_CXX PRIVATE trackbed_warnings)
  target_link_libraries(trackbed PRIVATE trackbed_mpi)
  target_compile_definitions(trackbed PRIVATE TRACKBED_HAVE_MPI=1)
  set(TRACKBED_HAVE_MPI ON CACHE INTERNAL "trackbed run shares sweeps among MPI ranks")
  message(STATUS "MPI ${MPI_CXX_VERSION} found: mpirun -n N trackbed run … shares the cases")
else()
  set(TRACKBED_HAVE_MPI OFF CACHE INTERNAL "trackbed run shares sweeps among MPI ranks")
  message(STATUS "MPI not found or TRACKBED_MPI=OFF: trackbed run works on one process only (--jobs)")
endif()
