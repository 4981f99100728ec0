#!/bin/sh
# The main job: installs what is missing, builds, and runs the heavy-haul study.
# Default: the `quick` preset (30 t at 5, 60 and 100 km/h; a few minutes on 2 cores).
# Usage: [BUILD_DIR=DIR] [OUT=DIR] scripts/study.sh [--set preset=full] [other `trackbed run` options…]
#   BUILD_DIR: where to build (default: build/ of the repository);
#   OUT: the results folder (default: results/ of the repository; the model cache is OUT/cache).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$here/build}
case $build in /*) ;; *) build=$PWD/$build ;; esac
out=${OUT:-$here/results}
case $out in /*) ;; *) out=$PWD/$out ;; esac
"$here/scripts/setup.sh"
BUILD_DIR=$build "$here/scripts/build.sh"
if [ "$#" -eq 0 ]; then set -- --set preset=quick; fi
"$build/bin/trackbed" run heavy-haul-study --out "$out" "$@"
echo "report: $out/report.md"
