#!/bin/sh
# The main job: installs what is missing, builds, and runs the heavy-haul study.
# Default: the `quick` preset (30 t at 5, 60 and 100 km/h; a few minutes on 2 cores).
# Usage: scripts/study.sh [--set preset=full] [other `trackbed run` options…]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh"
"$here/scripts/build.sh"
if [ "$#" -eq 0 ]; then set -- --set preset=quick; fi
"$here/build/bin/trackbed" run heavy-haul-study --out "$here/results" "$@"
echo "report: $here/results/report.md"
