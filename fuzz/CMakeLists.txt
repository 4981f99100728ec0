# libFuzzer targets, one per input reader (docs/robustness.md). Built only with
# -DTRACKBED_BUILD_FUZZERS=ON and clang; scripts/fuzz.sh configures such a build (with
# -DTRACKBED_SANITIZE=ON for ASan + UBSan) and runs each target.
#
# Each target compiles the reader's own sources instead of linking the whole library: the
# fuzz build then instruments (and compiles) only the code under test, a few files instead
# of every solver of the project.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(STATUS "fuzz/: libFuzzer needs clang (CMAKE_CXX_COMPILER=clang++); fuzzers skipped")
  return()
endif()

set(FUZZ_CORPUS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(P ${PROJECT_SOURCE_DIR})
set(COMMON_SOURCES ${P}/common/fnv1a.cpp ${P}/common/input_error.cpp ${P}/common/text_encoding.cpp
  ${P}/common/toml_input.cpp)

# trackbed_add_fuzzer(NAME SOURCES ... [LIBRARIES ...])
function(trackbed_add_fuzzer NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${NAME} ${ARG_SOURCES} ${COMMON_SOURCES})
  target_include_directories(${NAME} PRIVATE ${PROJECT_SOURCE_DIR})
  target_include_directories(${NAME} SYSTEM PRIVATE ${TOML11_INCLUDE_DIR})
  # Coverage feedback for every source of the target; a UBSan finding aborts so libFuzzer
  # records it as a crash instead of printing and going on.
  target_compile_options(${NAME} PRIVATE -fsanitize=fuzzer -fno-sanitize-recover=all -g)
  target_link_options(${NAME} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${NAME} PRIVATE ${ARG_LIBRARIES} trackbed_warnings)
  set_target_properties(${NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz")
  # Smoke run: every corpus input once (seconds). A crash or sanitizer report fails it.
  if(TRACKBED_BUILD_TESTS AND EXISTS ${FUZZ_CORPUS_DIR}/${NAME})
    add_test(NAME ${NAME}_smoke COMMAND ${NAME} -runs=0 -rss_limit_mb=2048 ${FUZZ_CORPUS_DIR}/${NAME})
    set_tests_properties(${NAME}_smoke PROPERTIES LABELS unit TIMEOUT 120)
  endif()
  # Inputs that once crashed (or broke a property) and are kept until, and after, the fix.
  if(TRACKBED_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${NAME})
    add_test(NAME ${NAME}_regressions
      COMMAND ${NAME} -runs=0 -rss_limit_mb=2048 ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${NAME})
    set_tests_properties(${NAME}_regressions PROPERTIES LABELS unit TIMEOUT 120)
  endif()
endfunction()

trackbed_add_fuzzer(fuzz_track_description
  SOURCES fuzz_track_description.cpp ${P}/track/track_description.cpp)
trackbed_add_fuzzer(fuzz_vehicle_urdf
  SOURCES fuzz_vehicle_urdf.cpp ${P}/vehicles/vehicle_description.cpp
          ${P}/vehicles/urdf_rail_tags.cpp ${P}/vehicles/urdf_expansion.cpp
  LIBRARIES Eigen3::Eigen urdfdom::urdfdom_model trackbed::tinyxml)
trackbed_add_fuzzer(fuzz_irregularity_spec
  SOURCES fuzz_irregularity_spec.cpp ${P}/contact/irregularity.cpp
          ${P}/contact/irregularity_spectra.cpp ${P}/contact/fft.cpp)
trackbed_add_fuzzer(fuzz_profile_csv
  SOURCES fuzz_profile_csv.cpp ${P}/contact/profile_curve.cpp)
trackbed_add_fuzzer(fuzz_contact_model_spec
  SOURCES fuzz_contact_model_spec.cpp ${P}/contact/contact_model_spec.cpp
          ${P}/contact/profile_curve.cpp ${P}/contact/contact_geometry.cpp
          ${P}/contact/hertz_ellipse.cpp ${P}/contact/elliptic_integrals.cpp
          ${P}/contact/hertz_contact.cpp)
trackbed_add_fuzzer(fuzz_parameter_set
  SOURCES fuzz_parameter_set.cpp ${P}/framework/run/parameters.cpp)
trackbed_add_fuzzer(fuzz_reduced_model_cache
  SOURCES fuzz_reduced_model_cache.cpp ${P}/track/reduced_model_cache.cpp
  LIBRARIES Eigen3::Eigen)
