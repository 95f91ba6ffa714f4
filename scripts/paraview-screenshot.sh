#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
# docs/paraview-gui.png: the ParaView GUI under Xvfb with the Slicemap plugin,
# Examples/ParaView/gui_voxelize.py applied to bunny00 (after
# scripts/setup-paraview.sh). Xvfb keeps its screen in an XWD file
# (-fbdir), which is cropped and saved as PNG.
set -eu
cd "$(dirname "$0")/.."
BUILD_DIR=${SLICEMAP_PARAVIEW_BUILD_DIR:-build-paraview}
OUT=${1:-docs/paraview-gui.png}
fb=$(mktemp -d)
display=:$((90 + $$ % 100))
Xvfb "$display" -screen 0 1280x800x24 -fbdir "$fb" -nolisten tcp &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$fb"' EXIT
sleep 2
SLICEMAP_MESH=$(pwd)/build/Data/meshes/bunny00.off DISPLAY=$display \
  "$BUILD_DIR/bin/paraview" --dr --script=Examples/ParaView/gui_voxelize.py &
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
