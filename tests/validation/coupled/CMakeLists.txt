# Coupled-run validation (label validation): the trackbed command on a small test track.
add_executable(validation_coupled_smooth test_coupled_smooth.cpp run_helpers.cpp)
target_link_libraries(validation_coupled_smooth PRIVATE trackbed_track_subgrade_core
  GTest::gtest GTest::gtest_main)
target_compile_definitions(validation_coupled_smooth PRIVATE
  TRACKBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TRACKBED_BIN="$<TARGET_FILE:trackbed>"
  TRACKBED_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
add_dependencies(validation_coupled_smooth trackbed track_subgrade heavy_haul_study)
add_test(NAME validation_coupled_smooth COMMAND validation_coupled_smooth)
set_tests_properties(validation_coupled_smooth PROPERTIES LABELS validation TIMEOUT 3600)

add_executable(validation_study_30t test_study_30t.cpp run_helpers.cpp)
target_link_libraries(validation_study_30t PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(validation_study_30t PRIVATE
  TRACKBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TRACKBED_BIN="$<TARGET_FILE:trackbed>"
  TRACKBED_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
add_dependencies(validation_study_30t trackbed track_subgrade heavy_haul_study)
add_test(NAME validation_study_30t COMMAND validation_study_30t)
set_tests_properties(validation_study_30t PROPERTIES LABELS "validation;study" TIMEOUT 14400)
