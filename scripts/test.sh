#!/bin/sh
# Installs what is missing, builds, and runs the default test suite (label `unit`).
# Longer checks: scripts/test.sh -L validation   (see README.md, "Tests").
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh"
"$here/scripts/build.sh"
if [ "$#" -eq 0 ]; then set -- -L unit; fi
cd "$here/build" && ctest --output-on-failure -j"$(nproc)" "$@"
