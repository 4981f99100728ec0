trackbed_add_gtest(test_framework_parameters LABEL unit SOURCES test_parameters.cpp test_case_output.cpp test_finished_case_inputs.cpp test_step_fitting_output.cpp test_fixed_step_rk3.cpp test_fixed_step_verlet.cpp test_fixed_step_common.cpp test_integrator_stability.cpp test_process_model_store.cpp test_case_summary_json.cpp test_stress_state.cpp
  LIBRARIES trackbed_framework SimTKsimbody SimTKmath SimTKcommon)

# Monte Carlo over seeds: the t quantiles and sample statistics on hand-worked numbers, the
# seed-list syntax and its refusals, seed groups and the stopping rule on made-up case results.
trackbed_add_gtest(test_framework_seeds LABEL unit SOURCES test_student_t.cpp test_sample_statistics.cpp
  test_seed_list.cpp test_seed_stopping_rule.cpp
  LIBRARIES trackbed_framework)

# The results format (docs/results-format.md, docs/schema/) checked on real output. The
# fixture results_sample runs two tiny sweeps of heavy-haul-study on the small test track
# (make_results_sample.py: about 15 s of CPU, most of it building the track's reduced model);
# test_results_schema validates them with the jsonschema package (python3-jsonschema, a
# complete implementation of JSON Schema 2020-12 by others, so the schema files are shown to
# mean what the page says to any validator; reasons in check_results_schema.py);
# test_results_reader reads them back through the typed reader and the column functions.
set(RESULTS_SAMPLE_DIR ${CMAKE_CURRENT_BINARY_DIR}/results-sample)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME results_format_sample
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_results_sample.py
            $<TARGET_FILE:trackbed> ${PROJECT_SOURCE_DIR} ${RESULTS_SAMPLE_DIR})
  add_test(NAME test_results_schema
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_results_schema.py
            ${PROJECT_SOURCE_DIR}/docs/schema ${RESULTS_SAMPLE_DIR})
else()
  # No silent skip: the results format stays checked, or the run says what is missing.
  foreach(t results_format_sample test_results_schema)
    add_test(NAME ${t} COMMAND sh -c "echo 'python3 not found: run scripts/setup.sh' >&2; exit 1")
  endforeach()
endif()
set_tests_properties(results_format_sample PROPERTIES LABELS unit TIMEOUT 600
  FIXTURES_SETUP results_sample)
set_tests_properties(test_results_schema PROPERTIES LABELS unit TIMEOUT 60
  FIXTURES_REQUIRED results_sample)
trackbed_add_gtest(test_results_reader LABEL unit SOURCES test_results_reader.cpp
  LIBRARIES trackbed_framework TIMEOUT 60)
target_compile_definitions(test_results_reader PRIVATE TRACKBED_RESULTS_SAMPLE="${RESULTS_SAMPLE_DIR}")
set_tests_properties(test_results_reader PROPERTIES FIXTURES_REQUIRED results_sample)
add_dependencies(test_results_reader trackbed track_subgrade heavy_haul_study)

# framework/ names no plugin or scenario (its files are read; the names are the folders of
# plugins/ and scenarios/).
add_test(NAME test_framework_no_plugin_names
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/no_plugin_names_check.cmake)
set_tests_properties(test_framework_no_plugin_names PROPERTIES LABELS unit TIMEOUT 60)

# `trackbed bench …` hands its arguments to the benchmark program beside it, and says so in
# one line when that program is missing.
if(TRACKBED_BUILD_BENCH)
  set(_bench_built ON)
else()
  set(_bench_built OFF)
endif()
add_test(NAME test_framework_bench_forwarding
  COMMAND ${CMAKE_COMMAND} -DTRACKBED=$<TARGET_FILE:trackbed> -DBENCH_BUILT=${_bench_built}
          -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/bench-forwarding
          -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_forwarding_check.cmake)
set_tests_properties(test_framework_bench_forwarding PROPERTIES LABELS unit TIMEOUT 120)

# `trackbed check` (docs/code-checks.md, docs/settlement.md): its formulas against hand-worked
# numbers and the settlement input's checks, and the command on the results sample (numbers
# against the case summaries; --code, --settlement; bad input exits 2).
trackbed_add_gtest(test_code_check_formulas LABEL unit SOURCES test_code_check_formulas.cpp
  test_arema_eisenmann_formulas.cpp test_li_selig_settlement.cpp test_settlement_input.cpp
  test_elastic_deviator_ratio.cpp
  LIBRARIES trackbed_framework trackbed_track TIMEOUT 60)
trackbed_add_gtest(test_check_command LABEL unit SOURCES test_check_command.cpp
  LIBRARIES nlohmann_json::nlohmann_json trackbed_framework TIMEOUT 60)
target_compile_definitions(test_check_command PRIVATE TRACKBED_RESULTS_SAMPLE="${RESULTS_SAMPLE_DIR}"
  TRACKBED_CLI="$<TARGET_FILE:trackbed>")
set_tests_properties(test_check_command PROPERTIES FIXTURES_REQUIRED results_sample)
add_dependencies(test_check_command trackbed track_subgrade heavy_haul_study)

# Running safety and ride (docs/safety-and-ride.md): the indices on synthetic records with
# hand-worked answers, and a short coupled run on the small test track whose summary carries
# them (the run reuses the results sample's reduced model: a few seconds).
trackbed_add_gtest(test_safety_ride_indices LABEL unit
  SOURCES test_running_safety.cpp test_ride_indices.cpp
  LIBRARIES trackbed_framework TIMEOUT 60)
trackbed_add_gtest(test_safety_ride_run LABEL unit SOURCES test_safety_ride_run.cpp
  LIBRARIES trackbed_framework trackbed_contact nlohmann_json::nlohmann_json TIMEOUT 120)
target_compile_definitions(test_safety_ride_run PRIVATE TRACKBED_RESULTS_SAMPLE="${RESULTS_SAMPLE_DIR}"
  TRACKBED_CLI="$<TARGET_FILE:trackbed>" SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/safety-ride-run")
set_tests_properties(test_safety_ride_run PROPERTIES FIXTURES_REQUIRED results_sample)
add_dependencies(test_safety_ride_run trackbed track_subgrade heavy_haul_study)

# The field output (docs/fields.md) read back with VTK's own reader (python3-vtk9, for the
# system Python: /usr/bin/python3, not an interpreter found first on PATH): a coupled run on a
# 7.8 m cut of the small test track against its probes' histories (label ci: it builds that
# track's model with field rows, about 15 s of one core, and runs 1.7 s of one wagon), the static
# field of `trackbed static --field` against its printed probes, and the refusals of bad input.
find_program(TRACKBED_VTK_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(_vtk_python_ok OFF)
if(TRACKBED_VTK_PYTHON)
  execute_process(COMMAND ${TRACKBED_VTK_PYTHON} -c "import vtk, numpy, jsonschema"
                  RESULT_VARIABLE _vtk_python_status OUTPUT_QUIET ERROR_QUIET)
  if(_vtk_python_status EQUAL 0)
    set(_vtk_python_ok ON)
  endif()
endif()
foreach(mode run static errors)
  set(t test_field_output_${mode})
  if(_vtk_python_ok)
    add_test(NAME ${t}
      COMMAND ${TRACKBED_VTK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_field_output.py ${mode}
              $<TARGET_FILE:trackbed> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/field-output)
  else()
    # No silent skip: the field output stays checked, or the run says what is missing.
    add_test(NAME ${t} COMMAND sh -c "echo '/usr/bin/python3 with vtk, numpy and jsonschema not found (python3-vtk9, python3-jsonschema): run scripts/setup.sh' >&2; exit 1")
  endif()
endforeach()
set_tests_properties(test_field_output_run PROPERTIES LABELS ci TIMEOUT 300)
set_tests_properties(test_field_output_static test_field_output_errors PROPERTIES LABELS unit TIMEOUT 120)
