# trackbed_add_plugin(NAME SOURCES src... [LIBRARIES lib...])
# Builds a trackbed plugin: a MODULE library with hidden visibility and the one exported,
# versioned entry point (see framework/plugin/plugin_api.h). Output goes to the build tree's
# plugin directory, so `trackbed` finds it without installing.
function(trackbed_add_plugin NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_library(${NAME} MODULE ${ARG_SOURCES})
  target_link_libraries(${NAME} PRIVATE ${ARG_LIBRARIES})
  if(TARGET trackbed_framework)
    target_link_libraries(${NAME} PRIVATE trackbed_framework)
  elseif(TARGET trackbed::framework)
    target_link_libraries(${NAME} PRIVATE trackbed::framework)
  endif()
  set_target_properties(${NAME} PROPERTIES
    PREFIX "libtrackbed_"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(DEFINED TRACKBED_BUILD_PLUGIN_DIR)
    set_target_properties(${NAME} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${TRACKBED_BUILD_PLUGIN_DIR}")
  endif()
endfunction()
