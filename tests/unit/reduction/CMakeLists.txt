add_library(trackbed_reduction_test_models STATIC small_track_model.cpp round_off_variant.cpp)
target_link_libraries(trackbed_reduction_test_models PUBLIC trackbed_track ${CMAKE_DL_LIBS}
  PRIVATE trackbed_warnings)
# round_off_variant.h is used by tests/validation/coupled as well.
target_include_directories(trackbed_reduction_test_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

trackbed_add_gtest(test_reduction_sparse_cholesky LABEL unit SOURCES test_sparse_cholesky.cpp
  LIBRARIES trackbed_track)
trackbed_add_gtest(test_reduction_eigen_solver LABEL unit SOURCES test_eigen_solver.cpp
  LIBRARIES trackbed_reduction_test_models)
trackbed_add_gtest(test_reduction_rows LABEL unit SOURCES test_reduced_model_rows.cpp
  LIBRARIES trackbed_track)
trackbed_add_gtest(test_reduction_model_reduction LABEL unit SOURCES test_model_reduction.cpp
  LIBRARIES trackbed_reduction_test_models)
trackbed_add_gtest(test_reduction_moving_load LABEL unit
  SOURCES test_reduced_vs_full_moving_load.cpp LIBRARIES trackbed_reduction_test_models)
# The reduction's accuracy bounds (docs/reference/acceptance-bounds.md §3.2) on a meshed
# track (a 12 m coarse cut of the heavy-haul track): minutes (the full-order Newmark
# reference), hence label validation. It lives here because tests/validation/CMakeLists.txt
# does not pick up a reduction/ folder.
trackbed_add_gtest(test_reduction_fe_track_validation LABEL validation
  SOURCES test_reduced_vs_full_fe_track.cpp LIBRARIES trackbed_track TIMEOUT 3600)
# The reduced model against full order under broadband wheel forces, band by band.
add_library(trackbed_reduction_broadband STATIC broadband_comparison.cpp)
target_link_libraries(trackbed_reduction_broadband PUBLIC trackbed_track trackbed_contact
  PRIVATE trackbed_warnings)
trackbed_add_gtest(test_reduction_broadband LABEL unit SOURCES test_reduced_vs_full_broadband.cpp
  LIBRARIES trackbed_reduction_broadband trackbed_reduction_test_models)
trackbed_add_gtest(test_reduction_broadband_default_track LABEL validation
  SOURCES test_reduced_vs_full_broadband_default.cpp LIBRARIES trackbed_reduction_broadband
  TIMEOUT 7200)
# Two builds differing in round-off (renumbered DOFs, BLAS threads) agree: small test track
# (two reductions, ~20 s of one core) and the cut-off gap rule on the stand-in.
trackbed_add_gtest(test_reduction_reproducibility LABEL unit
  SOURCES test_reduction_reproducibility.cpp LIBRARIES trackbed_reduction_test_models)
trackbed_add_gtest(test_reduction_cache LABEL unit SOURCES test_reduced_model_cache.cpp
  LIBRARIES trackbed_reduction_test_models)
# Field rows (track/field_set.h): the small test track's planes, statics of the split on the
# stand-in, the settings' text without fields, the cache (a few seconds).
trackbed_add_gtest(test_reduction_field_rows LABEL unit SOURCES test_field_rows.cpp
  LIBRARIES trackbed_reduction_test_models)
# The model-code version in the cache key changes when an element or recovery constant does.
add_test(NAME test_reduction_model_code_version
  COMMAND ${CMAKE_COMMAND} -DSCRIPT=${PROJECT_SOURCE_DIR}/cmake/TrackbedModelCodeVersion.cmake
    -DSOURCE_ROOT=${PROJECT_SOURCE_DIR}
    -DSOURCE_LIST=$<TARGET_PROPERTY:trackbed_track,TRACKBED_MODEL_CODE_LIST>
    -DBUILD_VERSION_SOURCE=$<TARGET_PROPERTY:trackbed_track,TRACKBED_MODEL_CODE_VERSION_SOURCE>
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/model-code-version-test
    -P ${CMAKE_CURRENT_SOURCE_DIR}/model_code_version_test.cmake)
set_tests_properties(test_reduction_model_code_version PROPERTIES LABELS unit TIMEOUT 60)
