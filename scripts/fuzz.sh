#!/bin/sh
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz/ and runs each one in
# turn over its corpus (fuzz/corpus/<target>/), at the lowest priority.
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET (default 600)] [TARGET ...]
#   BUILD_DIR=... to build elsewhere; CMAKE_ARGS=... extra configure arguments.
# New inputs that increase coverage go to build-fuzz/corpus/<target>/ (the repository's
# seed corpus is only read); crashes go to build-fuzz/findings/<target>/.
# The log of each run, with libFuzzer's final stat line (cov: ft: execs), is
# build-fuzz/logs/<target>.log.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$here/build-fuzz}
seconds=${1:-600}
[ $# -gt 0 ] && shift
targets=${*:-"fuzz_track_description fuzz_vehicle_urdf fuzz_irregularity_spec fuzz_profile_csv fuzz_contact_model_spec fuzz_parameter_set fuzz_reduced_model_cache"}

# shellcheck disable=SC2086
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++-14 -DTRACKBED_SANITIZE=ON -DTRACKBED_BUILD_FUZZERS=ON \
    -DTRACKBED_BUILD_BENCH=OFF ${CMAKE_ARGS:-} >/dev/null
# shellcheck disable=SC2086
nice -n 19 cmake --build "$build" -j"${JOBS:-1}" --target $targets

# abort_on_error: a sanitizer report is a crash for libFuzzer; detect_leaks: a leak too.
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:allocator_may_return_null=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
for t in $targets; do
    mkdir -p "$build/corpus/$t" "$build/findings/$t" "$build/logs"
    echo "fuzz: $t for $seconds s"
    if ! nice -n 19 "$build/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -max_len=20000 -print_final_stats=1 -artifact_prefix="$build/findings/$t/" \
        "$build/corpus/$t" "$here/fuzz/corpus/$t" >"$build/logs/$t.log" 2>&1; then
        echo "fuzz: $t FOUND A PROBLEM (see $build/logs/$t.log, $build/findings/$t/)"
        status=1
    fi
    grep -E '^#[0-9]+ *DONE|stat::number_of_executed_units|stat::peak_rss' "$build/logs/$t.log" || true
done
exit $status
