trackbed_add_gtest(test_common_toml_input LABEL unit SOURCES test_toml_input.cpp LIBRARIES trackbed_common)
# Provenance: no file names a document outside the repository, and every
# docs/reference/<page>.md §N citation names an existing page and section (a CMake script:
# no build needed, ~1 s). The self-test shows the check fails on each kind of problem.
add_test(NAME test_common_provenance
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/provenance_check.cmake)
add_test(NAME test_common_provenance_selftest
  COMMAND ${CMAKE_COMMAND} -DCHECK_SCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/provenance_check.cmake
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/provenance_selftest
          -P ${CMAKE_CURRENT_SOURCE_DIR}/provenance_check_selftest.cmake)
set_tests_properties(test_common_provenance test_common_provenance_selftest
  PROPERTIES LABELS unit TIMEOUT 60)
trackbed_add_gtest(test_common_fnv1a LABEL unit SOURCES test_fnv1a.cpp LIBRARIES trackbed_common)
trackbed_add_gtest(test_common_text_encoding LABEL unit SOURCES test_text_encoding.cpp
  LIBRARIES trackbed_common)
