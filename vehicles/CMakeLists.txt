# trackbed_vehicles: see the header comment of each file in this folder.
file(GLOB vehicles_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
trackbed_add_library(trackbed_vehicles ${vehicles_SOURCES})
target_link_libraries(trackbed_vehicles PUBLIC trackbed_common Eigen3::Eigen
  SimTKsimbody SimTKmath SimTKcommon urdfdom::urdfdom_model trackbed::tinyxml)
# Debian's Simbody 3.7 is built without NDEBUG, and some of its inline State code changes layout
# with NDEBUG (SimTKcommon/internal/StateImpl.h, CacheEntryInfo). A translation unit that emits
# that code with NDEBUG defined corrupts the State at run time (a crash in realizeTopology), so
# this library's Simbody code is compiled as the library was. Its asserts stay active; they
# are cheap.
target_compile_options(trackbed_vehicles PRIVATE -UNDEBUG)
