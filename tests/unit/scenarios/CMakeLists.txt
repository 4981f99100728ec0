# The heavy-haul-study scenario's cases, from the plugin built in this tree.
trackbed_add_gtest(test_heavy_haul_study_cases LABEL unit SOURCES test_heavy_haul_study_cases.cpp
  LIBRARIES trackbed_framework trackbed_contact)
target_compile_definitions(test_heavy_haul_study_cases PRIVATE
  STUDY_PLUGIN_DIR="$<TARGET_FILE_DIR:heavy_haul_study>"
  TRACKBED_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
add_dependencies(test_heavy_haul_study_cases heavy_haul_study)

# The report finds the study's tables beside the plugin (build tree here; the installed tree
# through tests/unit/plugin/out_of_tree_test.cmake, which runs this test again).
trackbed_add_gtest(test_heavy_haul_study_report LABEL unit SOURCES test_heavy_haul_study_report.cpp
  LIBRARIES trackbed_framework)
target_compile_definitions(test_heavy_haul_study_report PRIVATE
  STUDY_PLUGIN_DIR="$<TARGET_FILE_DIR:heavy_haul_study>")
add_dependencies(test_heavy_haul_study_report heavy_haul_study)

# `trackbed describe scenario` against the scenario's own parameter list.
trackbed_add_gtest(test_describe_scenario LABEL unit SOURCES test_describe_scenario.cpp
  LIBRARIES trackbed_framework)
target_compile_definitions(test_describe_scenario PRIVATE
  STUDY_PLUGIN_DIR="$<TARGET_FILE_DIR:heavy_haul_study>" TRACKBED_CLI="$<TARGET_FILE:trackbed>")
add_dependencies(test_describe_scenario heavy_haul_study trackbed)
