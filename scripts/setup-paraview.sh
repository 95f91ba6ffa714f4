#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
# The ParaView flavour, beside the VTK 9.1 one (scripts/setup.sh first):
# Debian 12's ParaView 5.11 (paraview, paraview-dev, python3-paraview), whose
# python3-paraview conflicts with python3-vtk9, is downloaded as .debs and
# unpacked into a private prefix (dpkg-deb -x) instead of being installed, so
# Debian's VTK 9.1 stays as it is; only its dependencies that conflict with
# nothing are installed as packages. Then the Slicemap plugin is built from
# ParaView/ against ParaView's own VTK 9.2 into build-paraview/, whose bin/
# gets pvpython, pvbatch and paraview wrappers that load the plugin.
# Safe to run again. Environment: SLICEMAP_PARAVIEW_BUILD_DIR (build-paraview),
# SLICEMAP_PARAVIEW_PREFIX (where ParaView is unpacked; <build dir>/paraview),
# SLICEMAP_BUILD_DIR (the VTK 9.1 build the tests compare with; build),
# SLICEMAP_JOBS.
set -eu
cd "$(dirname "$0")/.."
ROOT=$(pwd)

BUILD_DIR=${SLICEMAP_PARAVIEW_BUILD_DIR:-build-paraview}
PREFIX=${SLICEMAP_PARAVIEW_PREFIX:-$BUILD_DIR/paraview}
VTK_BUILD_DIR=${SLICEMAP_BUILD_DIR:-build}
case $VTK_BUILD_DIR in
  /*) ;;
  *) VTK_BUILD_DIR=$ROOT/$VTK_BUILD_DIR ;;
esac
JOBS=${SLICEMAP_JOBS:-$(nproc)}
PARAVIEW_DEBS="paraview paraview-dev python3-paraview"
# ParaView's dependencies that the VTK 9.1 setup lacks (the rest it shares),
# the GUI's SVG icons, and MPI's launcher for pvbatch.
PACKAGES="libqt5help5 libqt5opengl5 libqt5svg5 tcl libeigen3-dev openmpi-bin libglew-dev"

# shellcheck disable=SC2086 # the list splits into packages
scripts/apt-install.sh setup-paraview $PACKAGES

mkdir -p "$BUILD_DIR"
PREFIX=$(cd "$(dirname "$PREFIX")" && pwd)/$(basename "$PREFIX")
if [ ! -x "$PREFIX/usr/bin/pvpython" ]; then
  debs=$(mktemp -d)
  (cd "$debs" && apt-get download $PARAVIEW_DEBS)
  rm -rf "$PREFIX.partial"
  for deb in "$debs"/*.deb; do
    dpkg-deb -x "$deb" "$PREFIX.partial"
  done
  rm -rf "$debs" "$PREFIX"
  mv "$PREFIX.partial" "$PREFIX"
fi

cmake -S ParaView -B "$BUILD_DIR" -G Ninja \
  -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$PREFIX/usr" \
  -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DSLICEMAP_VTK_BUILD_DIR="$VTK_BUILD_DIR"
cmake --build "$BUILD_DIR" -j "$JOBS"
echo "setup-paraview: built; try: $BUILD_DIR/bin/paraview (the plugin loads itself)"
