# Coupled-run validation (label validation): the trackbed command on a small test track, and
# the 30 t study on the default track (labels validation and study: long).
function(trackbed_add_coupled_validation NAME SOURCE LABELS TIMEOUT)
  add_executable(${NAME} ${SOURCE} run_helpers.cpp study_case.cpp half_space_train.cpp)
  target_link_libraries(${NAME} PRIVATE trackbed_track_subgrade_core GTest::gtest GTest::gtest_main
    trackbed_warnings)
  target_compile_definitions(${NAME} PRIVATE
    TRACKBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TRACKBED_BIN="$<TARGET_FILE:trackbed>"
    TRACKBED_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
  add_dependencies(${NAME} trackbed track_subgrade heavy_haul_study)
  add_test(NAME ${NAME} COMMAND ${NAME})
  set_tests_properties(${NAME} PROPERTIES LABELS "${LABELS}" TIMEOUT ${TIMEOUT})
endfunction()

# Label ci as well: under a minute, run by scripts/test.sh beside the unit label.
trackbed_add_coupled_validation(validation_coupled_smooth test_coupled_smooth.cpp "validation;ci" 3600)
trackbed_add_coupled_validation(validation_study_30t test_study_30t.cpp "validation;study" 14400)
# The closed-form elastic estimate the study test compares with (fast: label unit).
trackbed_add_gtest(test_half_space_train LABEL unit SOURCES test_half_space_train.cpp half_space_train.cpp
  LIBRARIES trackbed_common)
trackbed_add_coupled_validation(validation_integrator_accuracy test_integrator_accuracy.cpp "validation;study" 3600)
# The off-section (equivalent) track against the FE section on the default track (two 8-car
# runs, ~2 min once the default model is cached).
trackbed_add_coupled_validation(validation_off_section_track test_off_section_track.cpp "validation;study" 3600)
target_sources(validation_off_section_track PRIVATE wheel_load_bands.cpp)
# The [contact], [fe_section] and run-placement keys reach a coupled run (small track, one
# car: six short runs, about a minute).
trackbed_add_coupled_validation(validation_contact_inputs_run test_contact_inputs_run.cpp validation 1800)
# The creep damping in the integrator's stability check (small track, one car at 25 and 50
# km/h and a refused run: about 15 s once the small track's model is cached).
trackbed_add_coupled_validation(validation_creep_step_run test_creep_step_run.cpp "validation;ci" 900)
# Two default-track models differing only in round-off give the same coupled-run maxima
# (builds both models: 2 × 16 min at load 5, 3.5 GiB at a time).
trackbed_add_coupled_validation(validation_reproducible_reduction test_reproducible_reduction.cpp
  validation 7200)
target_link_libraries(validation_reproducible_reduction PRIVATE trackbed_reduction_test_models)
