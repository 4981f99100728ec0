# Validation of the full-order track–subgrade model (slow: label validation).
trackbed_add_gtest(validation_track_boussinesq LABEL validation SOURCES test_boussinesq_block.cpp
  LIBRARIES trackbed_track)
# 12 s: also label ci (scripts/test.sh runs it beside the unit label).
set_tests_properties(validation_track_boussinesq PROPERTIES LABELS "validation;ci")
trackbed_add_gtest(validation_track_convergence LABEL validation SOURCES test_heavy_haul_convergence.cpp
  LIBRARIES trackbed_track TIMEOUT 1800)
target_include_directories(validation_track_convergence PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/track)
trackbed_add_gtest(validation_track_calculix LABEL validation SOURCES test_calculix_comparison.cpp
  LIBRARIES trackbed_track)
target_include_directories(validation_track_calculix PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/track)
trackbed_add_gtest(validation_track_reflections LABEL validation SOURCES test_heavy_haul_reflections.cpp
  LIBRARIES trackbed_track TIMEOUT 1800)
target_include_directories(validation_track_reflections PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/track)
