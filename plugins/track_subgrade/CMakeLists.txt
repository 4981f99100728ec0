# track_subgrade: the force plugin that embeds the reduced track–subgrade model and the
# wheel–rail contact in Simbody. The logic is a static library (unit-tested directly);
# the plugin module adds only the entry point. The core is compiled with hidden visibility
# too, so that the module exports its entry point and not the core's symbols; the domain
# libraries it uses are shared and linked, not copied in.
add_library(trackbed_track_subgrade_core STATIC
  coupled_track.cpp
  creep_damping.cpp
  equivalent_track.cpp
  equivalent_track_cache.cpp
  irregularity_source.cpp
  nonnegative_least_squares.cpp
  probe_tensor_batch.cpp
  reduced_model_source.cpp
  section_handover.cpp
  section_receptance.cpp
  track_subgrade_coupling.cpp
  track_subgrade_force.cpp
  wheelset_creep.cpp)
# LAPACK: dgehrd (Hessenberg reduction) for the section's point receptance; its BLAS: dgemm
# for the probe tensors of a block of samples.
find_package(LAPACK REQUIRED)
target_link_libraries(trackbed_track_subgrade_core
  PUBLIC trackbed_framework trackbed_track trackbed_contact trackbed_vehicles
  PRIVATE ${LAPACK_LIBRARIES} trackbed_warnings)
# The version of the equivalent track's fit, for its on-disk cache (equivalent_track_cache.h):
# a hash of the files that decide the fit, generated like the reduced model's
# (cmake/TrackbedModelCodeVersion.cmake). The reduced model's own version is in its hash.
set(TRACKBED_EQUIVALENT_TRACK_SOURCES
  plugins/track_subgrade/equivalent_track.cpp plugins/track_subgrade/equivalent_track.h
  plugins/track_subgrade/equivalent_track_cache.cpp plugins/track_subgrade/equivalent_track_cache.h
  plugins/track_subgrade/section_receptance.cpp plugins/track_subgrade/section_receptance.h
  plugins/track_subgrade/nonnegative_least_squares.cpp plugins/track_subgrade/nonnegative_least_squares.h)
set(_fit_code_list ${CMAKE_CURRENT_BINARY_DIR}/equivalent_track_sources.cmake)
file(CONFIGURE OUTPUT ${_fit_code_list}
  CONTENT "set(TRACKBED_EQUIVALENT_TRACK_SOURCES \"@TRACKBED_EQUIVALENT_TRACK_SOURCES@\")\n" @ONLY)
set(_fit_code_version ${CMAKE_CURRENT_BINARY_DIR}/generated/equivalent_track_code_version.cpp)
list(TRANSFORM TRACKBED_EQUIVALENT_TRACK_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/
  OUTPUT_VARIABLE _fit_code_files)
add_custom_command(OUTPUT ${_fit_code_version}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_ROOT=${PROJECT_SOURCE_DIR} -DSOURCE_LIST=${_fit_code_list}
    -DOUTPUT=${_fit_code_version} -DLIST_VARIABLE=TRACKBED_EQUIVALENT_TRACK_SOURCES
    -DHEADER=plugins/track_subgrade/equivalent_track_cache.h -DNAMESPACE=trackbed::track_subgrade
    -DVERSION_FUNCTION=equivalentTrackCodeVersion -DSOURCES_FUNCTION=equivalentTrackCodeSources
    -P ${PROJECT_SOURCE_DIR}/cmake/TrackbedModelCodeVersion.cmake
  DEPENDS ${_fit_code_files} ${_fit_code_list} ${PROJECT_SOURCE_DIR}/cmake/TrackbedModelCodeVersion.cmake
  COMMENT "Code version of the equivalent track's fit"
  VERBATIM)
target_sources(trackbed_track_subgrade_core PRIVATE ${_fit_code_version})

set_target_properties(trackbed_track_subgrade_core PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

trackbed_add_plugin(track_subgrade SOURCES track_subgrade_plugin.cpp
  LIBRARIES trackbed_track_subgrade_core)
