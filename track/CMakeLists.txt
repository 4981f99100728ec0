# trackbed_track: see the header comment of each file in this folder.
file(GLOB track_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
trackbed_add_library(trackbed_track ${track_SOURCES})
target_link_libraries(trackbed_track PUBLIC trackbed_common Eigen3::Eigen trackbed::cholmod
  Spectra::Spectra)

# The model-code version (track/model_definition.h): a hash of the files whose code defines a
# reduced model, part of its cache key, so that editing any of them makes every cached model
# a miss. Elements, mesher, assembly, probe recovery, reduction and its solver, the cached
# layout and its file format, and the key itself; the field rows a model may carry.
set(TRACKBED_MODEL_CODE_SOURCES
  track/beam_element.cpp track/beam_element.h
  track/hexahedron_element.cpp track/hexahedron_element.h
  track/isotropic_elasticity.cpp track/isotropic_elasticity.h
  track/spring_damper_element.h
  track/cross_section_mesh.cpp track/cross_section_mesh.h
  track/embankment_mesher.cpp track/embankment_mesher.h
  track/graded_spacing.cpp track/graded_spacing.h
  track/track_mesh.h
  track/assembly.cpp track/assembly.h
  track/full_model.h
  track/probe_recovery.cpp track/probe_recovery.h
  track/field_set.cpp track/field_set.h
  track/model_reduction.cpp track/model_reduction.h
  track/sparse_solver.cpp track/sparse_solver.h
  track/refined_solve.cpp track/refined_solve.h
  track/reduced_model.h
  track/reduced_model_cache.cpp track/reduced_model_cache.h
  track/model_definition.cpp track/model_definition.h
  # Not part of the model itself, but the resolved band it reports with every probe: a change
  # must not let finished cases (keyed by the model hash) keep old bands.
  track/mesh_resolution.cpp track/mesh_resolution.h
  track/resolved_band.cpp track/resolved_band.h)
# Files of this folder that do not define a reduced model: their values enter the key (the
# description's definitionText), or they only use a built model (interpolation, statics,
# eigenpairs, export, time stepping, load specs). A new file must be put in one list or the
# other, so that nothing that shapes the model is left out of the version by accident.
set(TRACKBED_TRACK_NON_MODEL_SOURCES
  track/track_description.cpp track/track_description.h
  track/reduced_model.cpp
  track/static_response.cpp track/static_response.h
  track/eigen_solver.cpp track/eigen_solver.h
  track/model_export.cpp track/model_export.h
  track/newmark.cpp track/newmark.h
  track/wheel_load_spec.cpp track/wheel_load_spec.h)
file(GLOB _track_files CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
foreach(_file IN LISTS _track_files)
  if(NOT _file IN_LIST TRACKBED_MODEL_CODE_SOURCES AND
     NOT _file IN_LIST TRACKBED_TRACK_NON_MODEL_SOURCES)
    message(FATAL_ERROR "track/CMakeLists.txt: ${_file} is in neither "
      "TRACKBED_MODEL_CODE_SOURCES (its code defines the reduced model) nor "
      "TRACKBED_TRACK_NON_MODEL_SOURCES; add it to one of them")
  endif()
endforeach()

set(_model_code_list ${CMAKE_CURRENT_BINARY_DIR}/model_code_sources.cmake)
file(CONFIGURE OUTPUT ${_model_code_list}
  CONTENT "set(TRACKBED_MODEL_CODE_SOURCES \"@TRACKBED_MODEL_CODE_SOURCES@\")\n" @ONLY)
set(_model_code_script ${PROJECT_SOURCE_DIR}/cmake/TrackbedModelCodeVersion.cmake)
set(_model_code_version ${CMAKE_CURRENT_BINARY_DIR}/generated/model_code_version.cpp)
list(TRANSFORM TRACKBED_MODEL_CODE_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/
  OUTPUT_VARIABLE _model_code_files)
add_custom_command(OUTPUT ${_model_code_version}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_ROOT=${PROJECT_SOURCE_DIR}
    -DSOURCE_LIST=${_model_code_list} -DOUTPUT=${_model_code_version} -P ${_model_code_script}
  DEPENDS ${_model_code_files} ${_model_code_list} ${_model_code_script}
  COMMENT "Model-code version of the reduced track model"
  VERBATIM)
target_sources(trackbed_track PRIVATE ${_model_code_version})
# For the test that the version follows the code (tests/unit/reduction).
set_target_properties(trackbed_track PROPERTIES
  TRACKBED_MODEL_CODE_LIST ${_model_code_list}
  TRACKBED_MODEL_CODE_VERSION_SOURCE ${_model_code_version})
