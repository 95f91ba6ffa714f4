#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
# Pictures of the ParaView GUI under Xvfb with the Slicemap plugin (after
# scripts/setup-paraview.sh): `voxelize` (default) docs/paraview-gui.png,
# Examples/ParaView/gui_voxelize.py applied to bunny00; `shadows`
# docs/paraview-shadows.png, Examples/ParaView/gui_shadows.py: the tree of
# slicemap.effects (written as .vtp by the VTK 9.1 build's Python) in the
# Render View (Slicemap). Xvfb keeps its screen in an XWD file (-fbdir),
# which is cropped and saved as PNG.
# Usage: scripts/paraview-screenshot.sh [voxelize|shadows] [OUTPUT.png]
set -eu
cd "$(dirname "$0")/.."
BUILD_DIR=${SLICEMAP_PARAVIEW_BUILD_DIR:-build-paraview}
PICTURE=${1:-voxelize}
scene=$(mktemp -d)
case $PICTURE in
  voxelize)
    OUT=${2:-docs/paraview-gui.png}
    script=Examples/ParaView/gui_voxelize.py ;;
  shadows)
    OUT=${2:-docs/paraview-shadows.png}
    script=Examples/ParaView/gui_shadows.py
    python_dir=$(sed -n 's/^SLICEMAP_PYTHON_DESTINATION:[A-Z]*=//p' build/CMakeCache.txt)
    PYTHONPATH=build/$python_dir /usr/bin/python3 - "$scene" <<'PY'
import os
import sys
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from slicemap import effects
branches, foliage = effects.tree(leaves=4000)
for name, data in (("ground", effects.ground_plane(2.5)), ("branches", branches), ("foliage", foliage)):
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.join(sys.argv[1], name + ".vtp"))
    writer.SetInputData(data)
    writer.Write()
PY
    ;;
  *)
    echo "paraview-screenshot: no picture '$PICTURE' (voxelize or shadows)" >&2
    exit 2 ;;
esac
fb=$(mktemp -d)
display=:$((90 + $$ % 100))
Xvfb "$display" -screen 0 1280x800x24 -fbdir "$fb" -nolisten tcp &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$fb" "$scene"' EXIT
sleep 2
SLICEMAP_MESH=$(pwd)/build/Data/meshes/bunny00.off SLICEMAP_SCENE_DIR=$scene DISPLAY=$display \
  "$BUILD_DIR/bin/paraview" --dr --script="$script" &
gui=$!
sleep "${SLICEMAP_SCREENSHOT_WAIT:-40}"
/usr/bin/python3 - "$fb/Xvfb_screen0" "$OUT" <<'PY'
import sys
import numpy
from PIL import Image
data = open(sys.argv[1], "rb").read()
header = numpy.frombuffer(data[:100], ">u4")
size, width, height, ncolors, line = header[0], header[4], header[5], header[19], header[12]
pixels = numpy.frombuffer(data, numpy.uint8, offset=size + 12 * ncolors, count=line * height)
pixels = pixels.reshape(height, line)[:, :width * 4].reshape(height, width, 4)
rgb = pixels[:, :, 2::-1]
# The window alone: the screen outside it stays black.
rows, cols = numpy.nonzero(rgb.any(axis=2))
Image.fromarray(rgb[:rows.max() + 1, :cols.max() + 1].copy()).save(sys.argv[2])
PY
kill $gui
echo "paraview-screenshot: wrote $OUT"
