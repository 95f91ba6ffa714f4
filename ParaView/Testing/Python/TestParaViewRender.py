# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvpython: a picture of the voxelized bunny as ParaView shows it (the
plugin's Voxelize, then Threshold of Occupancy, shown as surfaces), compared
with Testing/Data/Baseline/TestParaViewRender.png by VTK's image regression
test and pixel by pixel in colour (VTK 9.2's comparison passes the voxels drawn
in green; this test checks that they fail).

Usage: pvpython TestParaViewRender.py PLUGIN MESH OUTPUT_DIR"""

import os
import sys

from paraview.simple import (
    Delete,
    GetActiveViewOrCreate,
    GetDisplayProperties,
    LoadPlugin,
    Render,
    SaveScreenshot,
)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkTestingRendering import vtkTesting

HERE = os.path.dirname(os.path.abspath(__file__))
BASELINE = os.path.join(HERE, "..", "Data", "Baseline", "TestParaViewRender.png")
# The example's view of the voxels (Examples/ParaView/gui_voxelize.py): tested here.
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "Examples", "ParaView"))
from gui_voxelize import show_occupied  # noqa: E402


def render(plugin, mesh, picture, color=None):
    """The voxels as the example shows them (in `color` instead, if given)."""
    LoadPlugin(plugin, ns=globals())
    reader = SlicemapOFFReader(FileName=mesh)
    voxels = Voxelize(Input=reader, Dimensions=[40, 40, 32], Mode="Solid", Backend="GPU")
    view = GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    occupied = show_occupied(voxels, view)
    if color:
        GetDisplayProperties(occupied, view).DiffuseColor = color
    Render(view)
    SaveScreenshot(picture, view, ImageResolution=[400, 320])


def pixels(picture):
    """The picture's RGB as a float array (rows from the bottom, as VTK reads them)."""
    reader = vtkPNGReader()
    reader.SetFileName(picture)
    reader.Update()
    width, height, _ = reader.GetOutput().GetDimensions()
    values = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
    return values.reshape(height, width, -1)[..., :3].astype(float)


def colors_match(picture, baseline, tolerance=40, share=0.01):
    """Whether at most `share` of the pixels differ from the baseline's by more
    than `tolerance` in some channel: VTK 9.2's image comparison weighs
    structure and lightness, and passes a picture whose hues are wrong."""
    ours, theirs = pixels(picture), pixels(baseline)
    if ours.shape != theirs.shape:
        return False
    return (abs(ours - theirs).max(axis=-1) > tolerance).mean() <= share


def main(plugin, mesh, output):
    picture = os.path.join(output, "TestParaViewRender.png")
    render(plugin, mesh, picture)
    testing = vtkTesting()
    for arg in ("-V", BASELINE, "-T", output):
        testing.AddArgument(arg)
    if testing.RegressionTest(picture, 0.15) != vtkTesting.PASSED:
        raise SystemExit(f"{picture} differs from {BASELINE}")
    if not colors_match(picture, BASELINE):
        raise SystemExit(f"{picture}'s colours differ from {BASELINE}'s")
    # the voxels in green must fail (VTK's comparison alone passes them)
    green = os.path.join(output, "TestParaViewRender-green.png")
    Delete(GetActiveViewOrCreate("RenderView"))
    render(plugin, mesh, green, color=[0.3, 0.75, 0.3])
    if colors_match(green, BASELINE):
        raise SystemExit(f"{green}, the voxels in green, passed as {BASELINE}")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    main(*sys.argv[1:])
