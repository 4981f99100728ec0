# trackbed_add_plugin(NAME SOURCES src... [LIBRARIES lib...] [OUTPUT_DIRECTORY dir] [NO_INSTALL])
#
# Builds a trackbed plugin: a MODULE library named libtrackbed_<NAME>.so, compiled with hidden
# visibility so that only the entry point defined by TRACKBED_REGISTER_PLUGIN is exported
# (framework/api/plugin_api.h), linked against trackbed's framework library, and with
# TRACKBED_SIMBODY_VERSION set from the Simbody that CMake found (part of the build tag the host
# checks before it uses the plugin). The plugin records the API version of the headers it is
# compiled with (framework/api/api_version.h: generated in the build tree, installed with the
# headers), so it loads only into the trackbed those headers came from.
#
# In the trackbed source tree: the library goes to the build tree's plugin directory
# (TRACKBED_BUILD_PLUGIN_DIR), where the `trackbed` of that build tree finds it, and is
# installed to <prefix>/<libdir>/trackbed/plugins.
# Out of tree (after find_package(trackbed)): the library goes to <build>/plugins (or
# TRACKBED_PLUGIN_OUTPUT_DIR if set) and is installed to <prefix>/<libdir>/trackbed/plugins of
# the plugin project's own prefix; point TRACKBED_PLUGIN_PATH at either directory.
# OUTPUT_DIRECTORY overrides the output directory; NO_INSTALL adds no install rule (tests).
include_guard(GLOBAL)
include(GNUInstallDirs)

function(trackbed_add_plugin NAME)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "trackbed_add_plugin(${NAME}): no SOURCES given")
  endif()
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "trackbed_add_plugin(${NAME}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT DEFINED Simbody_VERSION_MAJOR OR NOT DEFINED Simbody_VERSION_MINOR)
    message(FATAL_ERROR "trackbed_add_plugin(${NAME}): Simbody's version is unknown; "
                        "call find_package(trackbed) (or, in tree, find Simbody) first")
  endif()

  add_library(${NAME} MODULE ${ARG_SOURCES})
  if(TARGET trackbed_framework)
    set(framework trackbed_framework)
    set(in_tree ON)
  elseif(TARGET trackbed::framework)
    set(framework trackbed::framework)
    set(in_tree OFF)
  else()
    message(FATAL_ERROR "trackbed_add_plugin(${NAME}): no trackbed framework target; "
                        "call find_package(trackbed) first")
  endif()
  target_link_libraries(${NAME} PRIVATE ${framework} ${ARG_LIBRARIES})
  if(TARGET trackbed_warnings)
    # In tree: the tree's warnings (top-level CMakeLists.txt), -Werror included when asked.
    target_link_libraries(${NAME} PRIVATE trackbed_warnings)
  endif()
  target_compile_definitions(${NAME} PRIVATE
    TRACKBED_SIMBODY_VERSION="${Simbody_VERSION_MAJOR}.${Simbody_VERSION_MINOR}")
  set_target_properties(${NAME} PROPERTIES
    PREFIX "libtrackbed_"
    SUFFIX ".so"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  # An undefined symbol is an error at link time, not a dlopen failure at run time.
  target_link_options(${NAME} PRIVATE "LINKER:--no-undefined")

  if(ARG_OUTPUT_DIRECTORY)
    set(output "${ARG_OUTPUT_DIRECTORY}")
  elseif(in_tree)
    set(output "${TRACKBED_BUILD_PLUGIN_DIR}")
  elseif(DEFINED TRACKBED_PLUGIN_OUTPUT_DIR)
    set(output "${TRACKBED_PLUGIN_OUTPUT_DIR}")
  else()
    set(output "${CMAKE_BINARY_DIR}/plugins")
  endif()
  set_target_properties(${NAME} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${output}")

  if(NOT ARG_NO_INSTALL)
    # Installed plugins find libtrackbed_framework.so two levels up (<libdir>/trackbed/plugins).
    set_target_properties(${NAME} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${NAME} LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}/trackbed/plugins")
  endif()
endfunction()
