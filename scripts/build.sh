#!/bin/sh
# Configures and builds trackbed (Release) in BUILD_DIR (default: build/ of the repository).
# Usage: [BUILD_DIR=DIR] scripts/build.sh [cmake args…]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$here/build}
case $build in /*) ;; *) build=$PWD/$build ;; esac
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build" -j"$(nproc)"
