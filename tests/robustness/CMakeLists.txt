# Robustness tests (docs/robustness.md, docs/input-checks.md): bad input through every
# reader and the command line (unit), numerical faults, interrupted sweeps, determinism and
# cache safety through coupled runs (validation).
set(ROBUSTNESS_RUN_DEPS trackbed track_subgrade heavy_haul_study)

trackbed_add_gtest(test_robustness_input_checks LABEL unit SOURCES test_input_checks.cpp
  LIBRARIES trackbed_framework trackbed_track trackbed_contact trackbed_vehicles TIMEOUT 300)
foreach(t test_robustness_input_checks)
  target_compile_definitions(${t} PRIVATE TRACKBED_CLI="$<TARGET_FILE:trackbed>")
  add_dependencies(${t} ${ROBUSTNESS_RUN_DEPS})
endforeach()

trackbed_add_gtest(test_robustness_run_faults LABEL validation SOURCES test_run_faults.cpp
  LIBRARIES nlohmann_json::nlohmann_json TIMEOUT 900)
# Under a minute: also label ci (scripts/test.sh runs it beside the unit label).
set_tests_properties(test_robustness_run_faults PROPERTIES LABELS "validation;ci")
trackbed_add_gtest(test_robustness_interrupted_sweep LABEL validation
  SOURCES test_interrupted_sweep.cpp LIBRARIES nlohmann_json::nlohmann_json TIMEOUT 1800)
trackbed_add_gtest(test_robustness_cache_run LABEL validation SOURCES test_cache_safety_run.cpp
  LIBRARIES trackbed_track nlohmann_json::nlohmann_json TIMEOUT 900)
foreach(t test_robustness_run_faults test_robustness_interrupted_sweep test_robustness_cache_run)
  target_compile_definitions(${t} PRIVATE TRACKBED_CLI="$<TARGET_FILE:trackbed>")
  add_dependencies(${t} ${ROBUSTNESS_RUN_DEPS})
endforeach()

# Unwritable output and cache folders, refused by every program at once (unit: each refusal
# takes milliseconds; a program that did not refuse is stopped by `timeout`).
trackbed_add_gtest(test_robustness_writable_folders LABEL unit SOURCES test_writable_folders.cpp
  LIBRARIES trackbed_common TIMEOUT 600)
target_compile_definitions(test_robustness_writable_folders PRIVATE TRACKBED_CLI="$<TARGET_FILE:trackbed>")
add_dependencies(test_robustness_writable_folders ${ROBUSTNESS_RUN_DEPS})
if(TRACKBED_BUILD_BENCH)
  # The benchmark programs are defined later (bench/ comes after tests/); generator
  # expressions and dependencies resolve at generation time.
  target_compile_definitions(test_robustness_writable_folders PRIVATE
    TRACKBED_BENCH_REDUCTION="$<TARGET_FILE:bench_reduction>"
    TRACKBED_BENCH_TRACK_MODEL="$<TARGET_FILE:bench_track_model>"
    TRACKBED_BENCH_VEHICLES="$<TARGET_FILE:bench_vehicles>"
    TRACKBED_BENCH_COUPLED="$<TARGET_FILE:trackbed-bench>")
  add_dependencies(test_robustness_writable_folders bench_reduction bench_track_model bench_vehicles
    trackbed-bench)
endif()

# Distributed sweeps (docs/cluster.md), on a tiny sweep whose track model comes from the
# results_sample fixture: mpirun --oversubscribe -n 3 against --jobs 2 byte for byte and bad
# input under mpirun (unit, about 20 s on 2 cores); a killed rank and a silent rank, each
# rerun to completion (validation, about 40 s).
if(TRACKBED_HAVE_MPI)
  trackbed_add_gtest(test_robustness_mpi_sweep_summary LABEL unit SOURCES test_mpi_sweep_summary.cpp TIMEOUT 300)
  trackbed_add_gtest(test_robustness_mpi_sweep_interrupted LABEL validation SOURCES test_mpi_sweep_interrupted.cpp
    TIMEOUT 900)
  foreach(t test_robustness_mpi_sweep_summary test_robustness_mpi_sweep_interrupted)
    target_compile_definitions(${t} PRIVATE TRACKBED_CLI="$<TARGET_FILE:trackbed>"
      TRACKBED_MPIEXEC="${MPIEXEC_EXECUTABLE}"
      RESULTS_SAMPLE_CACHE="${PROJECT_BINARY_DIR}/tests/unit/framework/results-sample/cache")
    add_dependencies(${t} ${ROBUSTNESS_RUN_DEPS})
    # mpirun refuses to start as root without both (CI containers run as root).
    set_tests_properties(${t} PROPERTIES FIXTURES_REQUIRED results_sample
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  endforeach()
endif()
