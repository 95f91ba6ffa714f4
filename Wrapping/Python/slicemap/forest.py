# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""A forest for shadow volumes: closed trees (a cone crown on a cylinder
trunk) on a ground patch, optionally with balloons drifting above, lit by a
low sun; shadows from ``vtkSlicemapShadowVolumePass`` (culled and clamped
with the receivers' slicemap, or not) or from VTK's ``vtkShadowMapPass``.

Trees and ground receive shadows; trees and balloons cast them (the balloons
receive none, so the pass can cull those whose shadow misses the ground).

Example
-------
>>> from slicemap import forest
>>> renderer, window = forest.forest_scene(size=(320, 240), rows=4)
>>> window.Render()
>>> renderer.GetPass().GetNumberOfCasters()
16
"""

import random

from vtkmodules.vtkCommonCore import vtkInformation
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkConeSource, vtkCylinderSource, vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkRenderer
from vtkmodules.vtkRenderingOpenGL2 import (
    vtkCameraPass,
    vtkRenderPassCollection,
    vtkSequencePass,
    vtkShadowMapPass,
)

from .effects import add_sun, colored_actor, ground_plane
from .picture import offscreen_window
from .vtkRenderingSlicemap import vtkSlicemapShadowVolumePass

SHADOWS = ("volumes", "map", "none")
SUN = (-1.0, -0.6, 1.1)  # where the sun is seen from, for a light to the origin
SUN_DISTANCE = 40.0


def pixels(window):
    """What `window` shows, without rendering again: a numpy (pixels, 3)
    uint8 array of RGB, rows from the bottom."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ShouldRerenderOff()
    grab.ReadFrontBufferOff()
    grab.Update()
    return vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())[:, :3].copy()


def tree():
    """One closed tree at the origin, 1.5 tall: a cone crown on a trunk."""
    crown = vtkConeSource()
    crown.SetResolution(10)
    crown.SetHeight(1.1)
    crown.SetRadius(0.38)
    crown.SetCenter(0.0, 0.0, 0.95)
    crown.SetDirection(0.0, 0.0, 1.0)
    trunk = vtkCylinderSource()
    trunk.SetResolution(8)
    trunk.SetHeight(0.45)
    trunk.SetRadius(0.07)
    trunk.SetCenter(0.0, 0.225, 0.0)
    trunk.Update()
    # vtkCylinderSource stands along y: turn it up
    upright = trunk.GetOutput()
    points = upright.GetPoints()
    for i in range(points.GetNumberOfPoints()):
        x, y, z = points.GetPoint(i)
        points.SetPoint(i, x, -z, y)
    # the turn mirrors nothing (a rotation), the winding stays outward
    parts = vtkAppendPolyData()
    parts.AddInputConnection(crown.GetOutputPort())
    parts.AddInputData(upright)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(parts.GetOutputPort())
    triangles.Update()
    return triangles.GetOutput()


def balloon():
    """A closed sphere of radius 0.3."""
    sphere = vtkSphereSource()
    sphere.SetRadius(0.3)
    sphere.SetThetaResolution(12)
    sphere.SetPhiResolution(8)
    sphere.Update()
    return sphere.GetOutput()


def _keys(actor, cast, receive):
    keys = vtkInformation()
    if cast:
        keys.Set(vtkSlicemapShadowVolumePass.CASTER(), 1)
    if receive:
        keys.Set(vtkSlicemapShadowVolumePass.RECEIVER(), 1)
    actor.SetPropertyKeys(keys)
    return actor


def shadow_map_pass(resolution=2048):
    """VTK's own shadow map pass (every opaque prop casts and receives),
    after its baker in a sequence under a camera pass, as VTK's
    TestShadowMapPass sets it up."""
    shadows = vtkShadowMapPass()
    shadows.GetShadowMapBakerPass().SetResolution(resolution)
    passes = vtkRenderPassCollection()
    passes.AddItem(shadows.GetShadowMapBakerPass())
    passes.AddItem(shadows)
    sequence = vtkSequencePass()
    sequence.SetPasses(passes)
    camera = vtkCameraPass()
    camera.SetDelegatePass(sequence)
    return camera


def forest_scene(
    size=(800, 600), rows=20, balloons=0, seed=3, shadows="volumes", culling=True, clamping=True
):
    """`rows` x `rows` trees on a ground patch and `balloons` balloons above,
    spread over twice the patch's width: (renderer, window), not yet
    rendered. `shadows` is "volumes" (vtkSlicemapShadowVolumePass with the
    given culling and clamping), "map" (vtkShadowMapPass) or "none"."""
    if shadows not in SHADOWS:
        raise ValueError(f"shadows must be one of {SHADOWS}, not {shadows!r}")
    rng = random.Random(seed)
    half = 0.6 * rows
    renderer = vtkRenderer()
    ground = colored_actor(ground_plane(half + 0.8), (0.78, 0.74, 0.6))
    renderer.AddActor(_keys(ground, False, True))
    shape = tree()
    for i in range(rows * rows):
        actor = colored_actor(shape, (0.22 + 0.1 * rng.random(), 0.5 + 0.15 * rng.random(), 0.2))
        actor.SetPosition(
            -half + 1.2 * (i % rows) + 0.6 + rng.uniform(-0.3, 0.3),
            -half + 1.2 * (i // rows) + 0.6 + rng.uniform(-0.3, 0.3),
            0.0,
        )
        s = rng.uniform(0.8, 1.25)
        actor.SetScale(s, s, s)
        renderer.AddActor(_keys(actor, True, True))
    ball = balloon()
    for _ in range(balloons):
        actor = colored_actor(ball, (0.85, 0.3 + 0.5 * rng.random(), 0.25))
        actor.SetPosition(
            rng.uniform(-2 * half, 2 * half),
            rng.uniform(-2 * half, 2 * half),
            rng.uniform(3.0, 6.0),
        )
        renderer.AddActor(_keys(actor, True, False))
    # far off: vtkShadowMapPass places its light camera at the light's position
    add_sun(renderer, tuple(SUN_DISTANCE * c for c in SUN))
    renderer.SetBackground(0.55, 0.68, 0.85)
    window = offscreen_window(*size)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    if shadows == "volumes":
        volumes = vtkSlicemapShadowVolumePass()
        volumes.SetCulling(culling)
        volumes.SetClamping(clamping)
        renderer.SetPass(volumes)
    elif shadows == "map":
        renderer.SetPass(shadow_map_pass())
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0.15 * rows, -1.1 * rows, 0.75 * rows)
    camera.SetFocalPoint(0.0, -0.1 * rows, 0.0)
    camera.SetViewUp(0.0, 0.0, 1.0)
    renderer.ResetCameraClippingRange()
    return renderer, window
