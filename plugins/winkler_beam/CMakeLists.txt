# winkler_beam: the force plugin that runs a train on rails as beams on a Winkler–Kelvin
# foundation (a preview coupling). The logic is a static library (unit-tested directly);
# the plugin module adds only the entry point.
add_library(trackbed_winkler_beam_core STATIC
  foundation_fit.cpp
  modal_winkler_beam.cpp
  winkler_beam_coupling.cpp
  winkler_beam_force.cpp
  winkler_foundation.cpp)
target_link_libraries(trackbed_winkler_beam_core
  PUBLIC trackbed_framework trackbed_track trackbed_contact SimTKsimbody
  PRIVATE trackbed_warnings)
set_target_properties(trackbed_winkler_beam_core PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

trackbed_add_plugin(winkler_beam SOURCES winkler_beam_plugin.cpp
  LIBRARIES trackbed_winkler_beam_core)
