#!/bin/sh
# Configures and builds trackbed (Release) in ./build. Usage: scripts/build.sh [cmake args…]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$here/build" -j"$(nproc)"
