#!/bin/sh
# Installs what is missing, builds with warnings as errors (TRACKBED_WERROR=ON), and runs the
# default test suite: label `unit` and label `ci`, the validation tests that take under a
# minute each. Longer checks: scripts/test.sh -L validation (README.md, "Tests"). BUILD_DIR=DIR builds and tests there (default: build/ of the repository).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$here/build}
case $build in /*) ;; *) build=$PWD/$build ;; esac
"$here/scripts/setup.sh"
BUILD_DIR=$build "$here/scripts/build.sh" -DTRACKBED_WERROR=ON
if [ "$#" -eq 0 ]; then set -- -L '^(unit|ci)$'; fi
cd "$build" && ctest --output-on-failure -j"$(nproc)" "$@"
