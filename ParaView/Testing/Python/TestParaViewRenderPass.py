# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvpython: Slicemap's transmittance shadows from ParaView's Python. A scene
of ParaView's own VTK (a ground plane, an opaque sphere and a half-transparent
box under one directional light) rendered with vtkSlicemapTransmittancePass
from the slicemap_paraview package (the plugin's modules wrapped against
ParaView's VTK 9.2), compared with
Testing/Data/Baseline/TestParaViewRenderPass.png by VTK's image regression
test; the pass must have found the light and the two opacity groups.

Usage: pvpython TestParaViewRenderPass.py OUTPUT_DIR"""

import os
import sys

from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkPlaneSource, vtkSphereSource
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkLight,
    vtkPolyDataMapper,
    vtkRenderer,
    vtkRenderWindow,
)
from vtkmodules.vtkTestingRendering import vtkTesting

from slicemap_paraview import vtkSlicemapTransmittancePass

BASELINE = os.path.join(
    os.path.dirname(os.path.abspath(__file__)),
    "..",
    "Data",
    "Baseline",
    "TestParaViewRenderPass.png",
)


def actor(source, color, opacity=1.0):
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    shown = vtkActor()
    shown.SetMapper(mapper)
    shown.GetProperty().SetColor(*color)
    shown.GetProperty().SetOpacity(opacity)
    shown.GetProperty().SetAmbient(0.25)
    return shown


def scene():
    """(renderer, window, pass): the shadowed scene, not yet rendered."""
    ground = vtkPlaneSource()
    ground.SetOrigin(-2.0, -2.0, 0.0)
    ground.SetPoint1(2.0, -2.0, 0.0)
    ground.SetPoint2(-2.0, 2.0, 0.0)
    sphere = vtkSphereSource()
    sphere.SetCenter(-0.6, 0.0, 0.8)
    sphere.SetRadius(0.5)
    sphere.SetThetaResolution(48)
    sphere.SetPhiResolution(32)
    box = vtkCubeSource()
    box.SetCenter(0.8, 0.3, 0.9)
    box.SetXLength(0.8)
    box.SetYLength(0.8)
    box.SetZLength(0.8)
    renderer = vtkRenderer()
    renderer.AddActor(actor(ground, (0.85, 0.82, 0.72)))
    renderer.AddActor(actor(sphere, (0.8, 0.35, 0.25)))
    renderer.AddActor(actor(box, (0.3, 0.5, 0.85), opacity=0.5))
    sun = vtkLight()
    sun.SetLightTypeToSceneLight()
    sun.SetPositional(False)
    sun.SetPosition(1.5, 0.8, 2.5)
    sun.SetFocalPoint(0.0, 0.0, 0.0)
    renderer.AddLight(sun)
    shadows = vtkSlicemapTransmittancePass()
    shadows.SetResolution(512)
    shadows.SetNumberOfSlices(128)
    renderer.SetPass(shadows)
    renderer.SetBackground(0.55, 0.68, 0.85)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(320, 240)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(1.0, -5.0, 3.2)
    camera.SetFocalPoint(0.0, 0.0, 0.4)
    camera.SetViewUp(0.0, 0.0, 1.0)
    renderer.ResetCameraClippingRange()
    return renderer, window, shadows


def main(output):
    renderer, window, shadows = scene()
    window.Render()
    found = (shadows.GetNumberOfShadowingLights(), shadows.GetNumberOfOpacityGroups())
    if found != (1, 2):
        raise SystemExit(
            f"the pass found {found[0]} lights and {found[1]} opacity groups, expected 1 and 2"
        )
    testing = vtkTesting()
    for arg in ("-V", BASELINE, "-T", output):
        testing.AddArgument(arg)
    testing.SetRenderWindow(window)
    passed = testing.RegressionTest(0.05) == vtkTesting.PASSED
    window.Finalize()
    if not passed:
        raise SystemExit(f"the render differs from {BASELINE}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(*sys.argv[1:])
