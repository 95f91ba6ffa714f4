# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvpython: a picture of the voxelized bunny as ParaView shows it (the
plugin's Voxelize, then Threshold of Occupancy, shown as surfaces), compared
with Testing/Data/Baseline/TestParaViewRender.png by VTK's image regression
test.

Usage: pvpython TestParaViewRender.py PLUGIN MESH OUTPUT_DIR"""

import ctypes
import os
import sys

from paraview.simple import GetActiveViewOrCreate, LoadPlugin, Render, SaveScreenshot
from vtkmodules.vtkTestingRendering import vtkTesting

HERE = os.path.dirname(os.path.abspath(__file__))
BASELINE = os.path.join(HERE, "..", "Data", "Baseline", "TestParaViewRender.png")
# The example's view of the voxels (Examples/ParaView/gui_voxelize.py): tested here.
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "Examples", "ParaView"))
from gui_voxelize import show_occupied  # noqa: E402


def render(plugin, mesh, picture):
    LoadPlugin(plugin, ns=globals())
    reader = SlicemapOFFReader(FileName=mesh)
    voxels = Voxelize(Input=reader, Dimensions=[40, 40, 32], Mode="Solid", Backend="GPU")
    view = GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    show_occupied(voxels, view)
    Render(view)
    SaveScreenshot(picture, view, ImageResolution=[400, 320])


def hold_display():
    """Keep a connection to the X server for the whole run: ParaView probes
    OpenGL with a window it closes again, and an X server (xvfb-run's) resets
    when its last client leaves, refusing the view's connection meanwhile."""
    return ctypes.CDLL("libX11.so.6").XOpenDisplay(None)


def main(plugin, mesh, output):
    hold_display()
    picture = os.path.join(output, "TestParaViewRender.png")
    render(plugin, mesh, picture)
    testing = vtkTesting()
    for arg in ("-V", BASELINE, "-T", output):
        testing.AddArgument(arg)
    if testing.RegressionTest(picture, 0.15) != vtkTesting.PASSED:
        raise SystemExit(f"{picture} differs from {BASELINE}")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    main(*sys.argv[1:])
