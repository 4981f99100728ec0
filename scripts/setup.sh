#!/bin/sh
# Installs every Debian package trackbed needs. Idempotent: does nothing when all are present.
# Run as root (or with sudo). Usage: scripts/setup.sh
# clang-14, libclang-rt-14-dev (libFuzzer, sanitizer runtimes) and llvm-14 serve scripts/fuzz.sh only;
# python3-jsonschema the results-format test (docs/results-format.md);
# Open MPI the distributed sweeps (docs/cluster.md); pybind11, python3-dev, numpy, pandas, pytest
# and h5py the Python module; libhdf5 the HDF5 results; libvtk9/python3-vtk9 the field output.
set -eu

PACKAGES="build-essential cmake ccache pkg-config git
libsimbody-dev liburdfdom-dev liburdfdom-headers-dev libtinyxml-dev
libeigen3-dev libsuitesparse-dev libspectra-dev libopenblas0-pthread libopenblas-pthread-dev
libcli11-dev libtoml11-dev nlohmann-json3-dev
libgtest-dev libgmock-dev libbenchmark-dev
gnuplot-nox calculix-ccx python3-jsonschema
clang-14 libclang-rt-14-dev llvm-14
libopenmpi-dev openmpi-bin
pybind11-dev python3-dev python3-numpy python3-pandas python3-pytest python3-h5py
libhdf5-dev libvtk9-dev python3-vtk9"

missing=""
for p in $PACKAGES; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing="$missing $p"
    fi
done

if [ -z "$missing" ]; then
    echo "setup: all packages present"
    exit 0
fi

echo "setup: installing$missing"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing
