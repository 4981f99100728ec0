# Robustness tests (docs/robustness.md, docs/input-checks.md): bad input through every
# reader and the command line (unit), numerical faults, interrupted sweeps, determinism and
# cache safety through coupled runs (validation).
set(ROBUSTNESS_RUN_DEPS trackbed track_subgrade heavy_haul_study)

trackbed_add_gtest(test_robustness_input_checks LABEL unit SOURCES test_input_checks.cpp
  LIBRARIES trackbed_framework TIMEOUT 300)
foreach(t test_robustness_input_checks)
  target_compile_definitions(${t} PRIVATE TRACKBED_CLI="$<TARGET_FILE:trackbed>")
  add_dependencies(${t} ${ROBUSTNESS_RUN_DEPS})
endforeach()

trackbed_add_gtest(test_robustness_run_faults LABEL validation SOURCES test_run_faults.cpp
  LIBRARIES nlohmann_json::nlohmann_json TIMEOUT 900)
trackbed_add_gtest(test_robustness_interrupted_sweep LABEL validation
  SOURCES test_interrupted_sweep.cpp LIBRARIES nlohmann_json::nlohmann_json TIMEOUT 1800)
trackbed_add_gtest(test_robustness_cache_run LABEL validation SOURCES test_cache_safety_run.cpp
  LIBRARIES trackbed_track nlohmann_json::nlohmann_json TIMEOUT 900)
foreach(t test_robustness_run_faults test_robustness_interrupted_sweep test_robustness_cache_run)
  target_compile_definitions(${t} PRIVATE TRACKBED_CLI="$<TARGET_FILE:trackbed>")
  add_dependencies(${t} ${ROBUSTNESS_RUN_DEPS})
endforeach()
