#!/bin/sh
# Builds the whole tree with AddressSanitizer + UndefinedBehaviorSanitizer
# (-DTRACKBED_SANITIZE=ON, RelWithDebInfo: optimised, with line numbers in the stacks) in
# build-asan/ and runs the unit tests there. NDEBUG stays undefined, as in every build of
# this project (top-level CMakeLists.txt: Debian's Simbody layout), so asserts are checked too.
# Usage: scripts/sanitize.sh [extra ctest arguments]
#   BUILD_DIR=... to build elsewhere; JOBS=N parallel compile jobs (default 2).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$here/build-asan}

cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTRACKBED_SANITIZE=ON \
    -DTRACKBED_BUILD_BENCH=OFF >/dev/null
nice -n 19 cmake --build "$build" -j"${JOBS:-2}"

# halt_on_error + abort_on_error: the first report fails the test that caused it, with its
# stack in the test's output. Leak checking is on (detect_leaks=1).
export ASAN_OPTIONS="abort_on_error=1:halt_on_error=1:detect_leaks=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$build"
nice -n 19 ctest -L unit --output-on-failure -j"${JOBS:-2}" "$@"
