# The heavy-haul-study scenario's cases, from the plugin built in this tree.
trackbed_add_gtest(test_heavy_haul_study_cases LABEL unit SOURCES test_heavy_haul_study_cases.cpp
  LIBRARIES trackbed_framework trackbed_contact)
target_compile_definitions(test_heavy_haul_study_cases PRIVATE
  STUDY_PLUGIN_DIR="$<TARGET_FILE_DIR:heavy_haul_study>"
  TRACKBED_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
add_dependencies(test_heavy_haul_study_cases heavy_haul_study)
