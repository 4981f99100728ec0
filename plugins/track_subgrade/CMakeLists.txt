# track_subgrade: the force plugin that embeds the reduced track–subgrade model and the
# wheel–rail contact in Simbody. The logic is a static library (unit-tested directly);
# the plugin module adds only the entry point.
add_library(trackbed_track_subgrade_core STATIC
  coupled_track.cpp
  equivalent_track.cpp
  irregularity_source.cpp
  nonnegative_least_squares.cpp
  reduced_model_source.cpp
  section_receptance.cpp
  track_subgrade_coupling.cpp
  track_subgrade_force.cpp
  wheelset_creep.cpp)
# LAPACK: dgehrd (Hessenberg reduction) for the section's point receptance.
find_package(LAPACK REQUIRED)
target_link_libraries(trackbed_track_subgrade_core PUBLIC trackbed_framework PRIVATE ${LAPACK_LIBRARIES})
target_compile_options(trackbed_track_subgrade_core PRIVATE -Wall -Wextra)

trackbed_add_plugin(track_subgrade SOURCES track_subgrade_plugin.cpp
  LIBRARIES trackbed_track_subgrade_core)
