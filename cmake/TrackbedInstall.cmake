# Install rules and the exported CMake package of trackbed, so that a user can write
#     find_package(trackbed REQUIRED)
#     trackbed_add_plugin(my_plugin SOURCES my_plugin.cpp)
# against an installed trackbed. Included once at the end of the top-level CMakeLists.txt,
# after every library target exists.
#
# Layout under the prefix:
#   bin/trackbed
#   <libdir>/libtrackbed_{framework,common,contact,track,vehicles}.so (RUNPATH $ORIGIN)
#   <libdir>/trackbed/plugins/libtrackbed_*.so           (in-tree plugins, trackbed_add_plugin)
#   <libdir>/trackbed/plugins/heavy-haul-study/reference/ (that plugin's tables)
#   <libdir>/cmake/trackbed/                              (this package)
#   include/trackbed/<folder>/*.h                         (#include "<folder>/<file>.h")
#   include/trackbed/framework/api/api_version.h          (generated: TrackbedApiVersion.cmake)
#   share/trackbed/vehicles/*.urdf (with common/*.urdf, the parts they include, and
#   consists/*.toml), share/trackbed/tracks/*.toml
include_guard(GLOBAL)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(TRACKBED_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/trackbed")
set(_trackbed_libraries trackbed_common trackbed_contact trackbed_track trackbed_vehicles
  trackbed_framework)

# Exported as trackbed::common, …, trackbed::framework.
foreach(library ${_trackbed_libraries})
  string(REPLACE "trackbed_" "" export_name "${library}")
  set_target_properties(${library} PROPERTIES EXPORT_NAME ${export_name})
endforeach()

# The installed program and plugins find the installed framework library relative to
# themselves, so a prefix can be moved (or staged with DESTDIR) and still work.
set_target_properties(trackbed PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

install(TARGETS trackbed RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(TARGETS ${_trackbed_libraries}
  EXPORT trackbedTargets
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/trackbed")
install(EXPORT trackbedTargets
  NAMESPACE trackbed::
  DESTINATION "${TRACKBED_INSTALL_CMAKEDIR}")

# Headers: every library folder's *.h, and the framework's public sub-folders.
foreach(folder common contact track vehicles framework/api framework/plugin framework/run)
  file(GLOB headers CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/${folder}/*.h")
  if(headers)
    install(FILES ${headers} DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/trackbed/${folder}")
  endif()
endforeach()
# The plugin API version generated from those headers: an out-of-tree plugin records it, and
# the installed trackbed (built from the same headers) accepts it.
include(TrackbedApiVersion)
install(FILES "${TRACKBED_API_VERSION_HEADER}"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/trackbed/framework/api")

# Data: the shipped vehicle and track descriptions.
file(GLOB _trackbed_vehicles CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/vehicles/*.urdf")
file(GLOB _trackbed_tracks CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/tracks/*.toml")
install(FILES ${_trackbed_vehicles} DESTINATION "${CMAKE_INSTALL_DATADIR}/trackbed/vehicles")
file(GLOB _trackbed_vehicle_parts CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/vehicles/common/*.urdf")
file(GLOB _trackbed_consists CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/vehicles/consists/*.toml")
install(FILES ${_trackbed_vehicle_parts} DESTINATION "${CMAKE_INSTALL_DATADIR}/trackbed/vehicles/common")
install(FILES ${_trackbed_consists} DESTINATION "${CMAKE_INSTALL_DATADIR}/trackbed/vehicles/consists")
install(FILES ${_trackbed_tracks} DESTINATION "${CMAKE_INSTALL_DATADIR}/trackbed/tracks")

# The package: config (re-finds the dependencies), version, the plugin helper.
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/trackbedConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/cmake/trackbedConfig.cmake"
  INSTALL_DESTINATION "${TRACKBED_INSTALL_CMAKEDIR}")
# Which installed trackbed a plugin project may build against. A plugin then loads only into
# the trackbed whose API version (version and header hash) it recorded: the host checks that.
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/cmake/trackbedConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${PROJECT_BINARY_DIR}/cmake/trackbedConfig.cmake"
  "${PROJECT_BINARY_DIR}/cmake/trackbedConfigVersion.cmake"
  "${CMAKE_CURRENT_LIST_DIR}/TrackbedPlugin.cmake"
  DESTINATION "${TRACKBED_INSTALL_CMAKEDIR}")
