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

# Axle loads follow the wagon files found; `wagon` names one file (wagon_files.cpp is compiled
# in, so that its name parsing is tested directly too).
trackbed_add_gtest(test_heavy_haul_study_wagons LABEL unit
  SOURCES test_heavy_haul_study_wagons.cpp ${PROJECT_SOURCE_DIR}/scenarios/heavy-haul-study/wagon_files.cpp
  LIBRARIES trackbed_framework trackbed_vehicles)
target_compile_definitions(test_heavy_haul_study_wagons PRIVATE
  STUDY_PLUGIN_DIR="$<TARGET_FILE_DIR:heavy_haul_study>"
  TRACKBED_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
add_dependencies(test_heavy_haul_study_wagons heavy_haul_study)

# `--set wagon=` run end to end on the small test track, on the reduced model the
# results_sample fixture (tests/unit/framework) builds into its cache for the same track.
trackbed_add_gtest(test_heavy_haul_study_wagon_run LABEL unit SOURCES test_heavy_haul_study_wagon_run.cpp
  TIMEOUT 300)
target_link_libraries(test_heavy_haul_study_wagon_run PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_heavy_haul_study_wagon_run PRIVATE
  TRACKBED_CLI="$<TARGET_FILE:trackbed>"
  TRACKBED_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  RESULTS_SAMPLE_CACHE="${PROJECT_BINARY_DIR}/tests/unit/framework/results-sample/cache"
  TRACKBED_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(test_heavy_haul_study_wagon_run trackbed heavy_haul_study track_subgrade)
set_tests_properties(test_heavy_haul_study_wagon_run PROPERTIES FIXTURES_REQUIRED results_sample)

# Monte Carlo over seeds end to end on the small test track: the results_sample fixture's
# three-seed sweep against its own case summaries, the stopping rule reusing its cases, and
# bad seed values refused (exit 2).
trackbed_add_gtest(test_heavy_haul_study_seeds_run LABEL unit SOURCES test_heavy_haul_study_seeds_run.cpp
  TIMEOUT 300)
target_link_libraries(test_heavy_haul_study_seeds_run PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_heavy_haul_study_seeds_run PRIVATE
  TRACKBED_CLI="$<TARGET_FILE:trackbed>"
  TRACKBED_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  RESULTS_SAMPLE_DIR="${PROJECT_BINARY_DIR}/tests/unit/framework/results-sample"
  TRACKBED_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(test_heavy_haul_study_seeds_run trackbed heavy_haul_study track_subgrade)
set_tests_properties(test_heavy_haul_study_seeds_run PROPERTIES FIXTURES_REQUIRED results_sample)

# The framework's engineering sections of report.md (running safety, ride, stress state,
# design-code checks, settlement) on the results sample's report against its case summaries,
# and --set settlement=FILE run again on a copy of it (every case reused: seconds).
trackbed_add_gtest(test_heavy_haul_study_engineering_report LABEL unit
  SOURCES test_heavy_haul_study_engineering_report.cpp TIMEOUT 120)
target_link_libraries(test_heavy_haul_study_engineering_report PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_heavy_haul_study_engineering_report PRIVATE
  TRACKBED_CLI="$<TARGET_FILE:trackbed>"
  TRACKBED_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  RESULTS_SAMPLE_DIR="${PROJECT_BINARY_DIR}/tests/unit/framework/results-sample"
  TRACKBED_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(test_heavy_haul_study_engineering_report trackbed heavy_haul_study track_subgrade)
set_tests_properties(test_heavy_haul_study_engineering_report PROPERTIES FIXTURES_REQUIRED results_sample)
