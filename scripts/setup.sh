#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
# Installs what Slicemap needs on Debian 12, builds it (with build/igl-venv,
# PyPI's libigl for the winding tests), and installs it into
# /usr/local (libraries, the `slicemap` Python package for Debian's python3,
# and the `slicemap` command). Safe to run again.
set -eu
cd "$(dirname "$0")/.."

PACKAGES="cmake ninja-build g++ pkg-config
  libvtk9-dev python3-vtk9 vtk9 python3-numpy python3-pytest
  libcgal-dev libcgal-demo libgmp-dev libmpfr-dev
  libopenvdb-dev libopenvdb-tools python3-openvdb libboost-iostreams-dev libtbb-dev
  libglm-dev libgl-dev libegl-dev libegl1 libgl1-mesa-dri libx11-dev
  xvfb xauth python3-matplotlib python3-venv python3-packaging doxygen"

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi

# shellcheck disable=SC2086 # the list splits into packages
scripts/apt-install.sh setup $PACKAGES

# Debian's interpreter, which sees Debian's VTK, whatever python3 is first on PATH.
PYTHON=/usr/bin/python3
PYTHON_DEST=$($PYTHON -c 'import sys; print("lib/python3.%d/dist-packages" % sys.version_info[1])')
BUILD_DIR=${SLICEMAP_BUILD_DIR:-build}
JOBS=${SLICEMAP_JOBS:-$(nproc)}

cmake -S . -B "$BUILD_DIR" -G Ninja \
  -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX=/usr/local \
  -DPython3_EXECUTABLE=$PYTHON \
  -DSLICEMAP_PYTHON_DESTINATION="$PYTHON_DEST"
cmake --build "$BUILD_DIR" -j "$JOBS"
# libigl, the winding tests' reference: without PyPI those tests skip, saying so
PYTHON=$PYTHON scripts/igl-venv.sh "$BUILD_DIR/igl-venv"
$SUDO cmake --install "$BUILD_DIR"
$SUDO ldconfig
echo "setup: installed; try: slicemap voxelize -o slicemap-demo.vti --picture slicemap-demo.png"
