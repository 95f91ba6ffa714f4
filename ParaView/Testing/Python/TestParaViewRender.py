"""pvpython: a picture of the voxelized bunny as ParaView shows it (the
plugin's Voxelize, then Threshold of Occupancy, shown as surfaces), compared
with Testing/Data/Baseline/TestParaViewRender.png by VTK's image regression
test.

Usage: pvpython TestParaViewRender.py PLUGIN MESH OUTPUT_DIR"""
import ctypes
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, LoadPlugin, Render, SaveScreenshot,
                             Show, Threshold)
from vtkmodules.vtkTestingRendering import vtkTesting

BASELINE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data", "Baseline",
                        "TestParaViewRender.png")


def render(plugin, mesh, picture):
    LoadPlugin(plugin, ns=globals())
    reader = SlicemapOFFReader(FileName=mesh)  # noqa: F821 (the plugin's)
    voxels = Voxelize(Input=reader, Dimensions=[40, 40, 32], Mode="Solid",  # noqa: F821
                      Backend="GPU")
    inside = Threshold(Input=voxels, Scalars=["POINTS", "Occupancy"],
                       LowerThreshold=1, UpperThreshold=1)
    view = GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    shown = Show(inside, view)
    ColorBy(shown, None)
    shown.Representation = "Surface With Edges"
    shown.DiffuseColor = [0.85, 0.55, 0.3]
    shown.EdgeColor = [0.45, 0.27, 0.12]
    view.CameraPosition = [1.2, 0.7, 2.2]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 1, 0]
    view.ResetCamera()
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
