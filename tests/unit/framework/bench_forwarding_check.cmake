# `trackbed bench …` runs the benchmark program beside the `trackbed` executable with the same
# arguments (framework/cli/bench_command.cpp). Checked here:
#   - with the program built (BENCH_BUILT): `bench coupled --help` prints the benchmark's own
#     options, a bad benchmark option ends with the benchmark's exit code 2, and `bench`
#     alone (no benchmark named) is refused with exit code 2;
#   - a `trackbed` alone in a folder (a copy: its RUNPATH names the build tree's libraries)
#     says in one line that the program is missing, naming the path it looked for, exit 1.
# Run: cmake -DTRACKBED=<trackbed> -DSCRATCH=<folder> -DBENCH_BUILT=ON|OFF -P bench_forwarding_check.cmake
foreach(var TRACKBED SCRATCH)
  if(NOT ${var})
    message(FATAL_ERROR "bench_forwarding_check: pass -D${var}=…")
  endif()
endforeach()

function(expect_run label expected_code expected_text)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err
    TIMEOUT 60)
  set(all "${out}${err}")
  if(NOT code EQUAL expected_code)
    message(FATAL_ERROR "bench_forwarding_check: ${label}: exit ${code}, expected ${expected_code}:\n${all}")
  endif()
  string(FIND "${all}" "${expected_text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "bench_forwarding_check: ${label}: no '${expected_text}' in:\n${all}")
  endif()
  set(last_output "${all}" PARENT_SCOPE)
endfunction()

if(BENCH_BUILT)
  expect_run("bench coupled --help" 0 "--track-damping" "${TRACKBED}" bench coupled --help)
  expect_run("bench --help" 0 "scaling" "${TRACKBED}" bench --help)
  # CLI11's range check in the benchmark program: bad input, exit 2, the option named.
  expect_run("bench coupled --cars 0" 2 "--cars" "${TRACKBED}" bench coupled --cars 0)
  expect_run("bench" 2 "subcommand" "${TRACKBED}" bench)
endif()

file(REMOVE_RECURSE "${SCRATCH}")
file(MAKE_DIRECTORY "${SCRATCH}")
file(COPY "${TRACKBED}" DESTINATION "${SCRATCH}")
get_filename_component(name "${TRACKBED}" NAME)
expect_run("bench without its program" 1 "\"${SCRATCH}/trackbed-bench\" is missing"
  "${SCRATCH}/${name}" bench coupled --help)
string(REGEX MATCHALL "\n" newlines "${last_output}")
list(LENGTH newlines count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "bench_forwarding_check: the missing-program message is not one line:\n${last_output}")
endif()
file(REMOVE_RECURSE "${SCRATCH}")
message(STATUS "bench_forwarding_check: passed (BENCH_BUILT=${BENCH_BUILT})")
