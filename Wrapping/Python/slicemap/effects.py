# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Scenes for the render passes: transmittance shadows of a procedural tree of
leaf quads, of a grass patch and of hair (lines); refraction and absorption of a
glass bunny.

All are ordinary VTK scenes (vtkRenderer, vtkActor, vtkLight); the effects
come from ``vtkSlicemapTransmittancePass`` or ``vtkSlicemapRefractionPass``
set on the renderer.

Example
-------
>>> from slicemap import effects
>>> renderer, window = effects.tree_scene(size=(320, 240), leaves=500)
>>> window.Render()
>>> effects.transmittance_pass(renderer).GetNumberOfShadowingLights()
1
"""

import math
import random

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkTubeFilter
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkLight,
    vtkPolyDataMapper,
    vtkRenderer,
)

from .picture import offscreen_window, png_writer
from .scenes import read_mesh
from .vtkRenderingSlicemap import vtkSlicemapRefractionPass, vtkSlicemapTransmittancePass


def colored_actor(polydata, color, opacity=1.0, ambient=0.25):
    """An actor of `polydata` in one `color` (RGB in 0 .. 1), diffuse 0.9."""
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(polydata)
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetColor(*color)
    prop.SetOpacity(opacity)
    prop.SetAmbient(ambient)
    prop.SetDiffuse(0.9)
    return actor


def ground_plane(half):
    """A square of side 2 x `half` in the plane z = 0, centred on the origin."""
    plane = vtkPlaneSource()
    plane.SetOrigin(-half, -half, 0.0)
    plane.SetPoint1(half, -half, 0.0)
    plane.SetPoint2(-half, half, 0.0)
    plane.Update()
    return plane.GetOutput()


def _quads(centers_normals_sizes, rng):
    """Quads (as polygons) centred at c, facing n, of side s, randomly spun."""
    points = vtkPoints()
    polys = vtkCellArray()
    for c, n, s in centers_normals_sizes:
        # two unit vectors orthogonal to n
        a = (1.0, 0.0, 0.0) if abs(n[0]) < 0.9 else (0.0, 1.0, 0.0)
        u = _normalize(_cross(n, a))
        v = _cross(n, u)
        spin = rng.uniform(0.0, 2.0 * math.pi)
        cu, su = math.cos(spin), math.sin(spin)
        e1 = [s * 0.5 * (cu * u[k] + su * v[k]) for k in range(3)]
        e2 = [s * 0.5 * (-su * u[k] + cu * v[k]) for k in range(3)]
        first = points.GetNumberOfPoints()
        for i, j in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            points.InsertNextPoint([c[k] + i * e1[k] + j * e2[k] for k in range(3)])
        polys.InsertNextCell(4, [first, first + 1, first + 2, first + 3])
    out = vtkPolyData()
    out.SetPoints(points)
    out.SetPolys(polys)
    return out


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _normalize(a):
    n = math.sqrt(sum(x * x for x in a)) or 1.0
    return tuple(x / n for x in a)


def tree(seed=1, leaves=4000, depth=5):
    """A procedural tree: (branches as tubes, leaf quads), both vtkPolyData.

    Branches split recursively (``depth`` levels, 3 children each, fixed
    ``seed``); ``leaves`` quads of side about 0.12 are scattered around the
    twigs' ends, randomly oriented.
    """
    rng = random.Random(seed)
    points = vtkPoints()
    lines = vtkCellArray()
    radii = []
    tips = []

    def grow(start, direction, length, radius, level):
        end = [start[k] + direction[k] * length for k in range(3)]
        i0 = points.InsertNextPoint(start)
        i1 = points.InsertNextPoint(end)
        radii.extend([radius, radius * 0.7])
        lines.InsertNextCell(2, [i0, i1])
        if level == 0:
            tips.append(end)
            return
        for _ in range(3):
            d = [direction[k] + rng.uniform(-0.9, 0.9) for k in range(3)]
            d[2] = abs(d[2]) + 0.3
            grow(end, _normalize(d), length * rng.uniform(0.6, 0.8), radius * 0.6, level - 1)

    grow((0.0, 0.0, 0.0), (0.0, 0.0, 1.0), 1.4, 0.12, depth)
    skeleton = vtkPolyData()
    skeleton.SetPoints(points)
    skeleton.SetLines(lines)
    from vtkmodules.vtkCommonCore import vtkDoubleArray

    r = vtkDoubleArray()
    r.SetName("radius")
    for value in radii:
        r.InsertNextValue(value)
    skeleton.GetPointData().SetScalars(r)
    tubes = vtkTubeFilter()
    tubes.SetInputData(skeleton)
    tubes.SetVaryRadiusToVaryRadiusByAbsoluteScalar()
    tubes.SetNumberOfSides(10)
    tubes.CappingOn()
    tubes.Update()
    branches = vtkPolyData()
    branches.DeepCopy(tubes.GetOutput())
    branches.GetPointData().SetScalars(None)

    specs = []
    for i in range(leaves):
        tip = tips[i % len(tips)]
        c = [tip[k] + rng.gauss(0.0, 0.22) for k in range(3)]
        n = _normalize([rng.gauss(0.0, 1.0) for _ in range(3)])
        specs.append((c, n, rng.uniform(0.09, 0.15)))
    return branches, _quads(specs, rng)


def grass(seed=2, blades=3000, half=1.0):
    """A patch of grass: ``blades`` thin, bent blades (triangles) in a square."""
    rng = random.Random(seed)
    points = vtkPoints()
    polys = vtkCellArray()
    for _ in range(blades):
        x, y = rng.uniform(-half, half), rng.uniform(-half, half)
        h = rng.uniform(0.25, 0.5)
        a = rng.uniform(0.0, 2.0 * math.pi)
        w = 0.02
        bend = rng.uniform(0.05, 0.2)
        dx, dy = math.cos(a), math.sin(a)
        first = points.GetNumberOfPoints()
        points.InsertNextPoint(x - w * dy, y + w * dx, 0.0)
        points.InsertNextPoint(x + w * dy, y - w * dx, 0.0)
        points.InsertNextPoint(x + bend * dx, y + bend * dy, h)
        polys.InsertNextCell(3, [first, first + 1, first + 2])
    out = vtkPolyData()
    out.SetPoints(points)
    out.SetPolys(polys)
    return out


def hair(seed=3, strands=4000, points=24, radius=0.5, length=1.0):
    """Hair on a head: ``strands`` polylines of ``points`` points, rooted on
    the top and back of a sphere of ``radius`` around the origin (the face,
    towards -y, bare), growing out
    and falling under gravity with some curl (fixed ``seed``), kept outside
    the head. Point normals (the outward direction across the strand) make VTK
    light the lines, so that they receive the shadows too."""
    from vtkmodules.vtkCommonCore import vtkFloatArray

    rng = random.Random(seed)
    points_out = vtkPoints()
    normals = vtkFloatArray()
    normals.SetNumberOfComponents(3)
    normals.SetName("Normals")
    lines = vtkCellArray()
    step = length / (points - 1)
    while lines.GetNumberOfCells() < strands:
        z = rng.uniform(-0.1, 1.0)
        phi = rng.uniform(0.0, 2.0 * math.pi)
        rho = math.sqrt(max(0.0, 1.0 - z * z))
        d = [rho * math.cos(phi), rho * math.sin(phi), z]
        if d[1] < 0.0 and z < 0.9:
            continue  # the face (towards -y) stays bare
        p = [radius * x for x in d]
        curl = rng.uniform(0.03, 0.15)
        lines.InsertNextCell(points)
        for _k in range(points):
            out = _normalize(p)
            t = _normalize(d)
            along = sum(o * x for o, x in zip(out, t))
            normals.InsertNextTuple(_normalize([o - along * x for o, x in zip(out, t)]))
            lines.InsertCellPoint(points_out.InsertNextPoint(p))
            d = [x + rng.gauss(0.0, curl) for x in d]
            d[2] -= 0.3
            d = _normalize(d)
            p = [p[i] + step * d[i] for i in range(3)]
            r = math.sqrt(sum(x * x for x in p))
            if r < 1.02 * radius:  # slide along the head, not into it
                p = [x * 1.02 * radius / r for x in p]
    out = vtkPolyData()
    out.SetPoints(points_out)
    out.SetLines(lines)
    out.GetPointData().SetNormals(normals)
    return out


def add_sun(renderer, position, intensity=1.0):
    """A directional scene light from `position` to the origin, added to `renderer`."""
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPositional(False)
    light.SetPosition(*position)
    light.SetFocalPoint(0.0, 0.0, 0.0)
    light.SetIntensity(intensity)
    renderer.AddLight(light)
    return light


def _setup(renderer, size, resolution, slices):
    shadow_pass = vtkSlicemapTransmittancePass()
    shadow_pass.SetResolution(resolution)
    shadow_pass.SetNumberOfSlices(slices)
    renderer.SetPass(shadow_pass)
    renderer.SetBackground(0.55, 0.68, 0.85)
    renderer.SetBackground2(0.2, 0.3, 0.5)
    renderer.GradientBackgroundOn()
    window = offscreen_window(*size)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    return window


def transmittance_pass(renderer):
    """The vtkSlicemapTransmittancePass set on `renderer` by the scenes here."""
    return renderer.GetPass()


def tree_scene(
    size=(800, 600), leaves=4000, seed=1, leaf_opacity=0.55, resolution=1024, slices=256
):
    """A tree of `leaves` half-transparent quads over a ground plane, lit by a
    low sun: (renderer, window), not yet rendered."""
    branches, foliage = tree(seed=seed, leaves=leaves)
    renderer = vtkRenderer()
    renderer.AddActor(colored_actor(ground_plane(5.0), (0.85, 0.82, 0.72)))
    renderer.AddActor(colored_actor(branches, (0.42, 0.3, 0.2)))
    renderer.AddActor(colored_actor(foliage, (0.3, 0.62, 0.25), opacity=leaf_opacity))
    add_sun(renderer, (2.0, 0.6, 2.6))
    window = _setup(renderer, size, resolution, slices)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(2.5, -11.0, 4.5)
    camera.SetFocalPoint(-1.0, 0.0, 1.6)
    camera.SetViewUp(0.0, 0.0, 1.0)
    renderer.ResetCameraClippingRange()
    return renderer, window


def grass_scene(
    size=(800, 600), blades=3000, seed=2, blade_opacity=0.4, resolution=1024, slices=256
):
    """A grass patch over a ground plane under a grazing sun: (renderer, window)."""
    renderer = vtkRenderer()
    renderer.AddActor(colored_actor(ground_plane(1.6), (0.7, 0.6, 0.45)))
    renderer.AddActor(
        colored_actor(grass(seed=seed, blades=blades), (0.35, 0.65, 0.2), opacity=blade_opacity)
    )
    add_sun(renderer, (-2.0, 1.0, 1.0))
    window = _setup(renderer, size, resolution, slices)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(1.2, -3.2, 2.0)
    camera.SetFocalPoint(0.0, 0.0, 0.1)
    camera.SetViewUp(0.0, 0.0, 1.0)
    renderer.ResetCameraClippingRange()
    return renderer, window


def hair_scene(
    size=(800, 600),
    strands=4000,
    seed=3,
    hair_opacity=0.3,
    resolution=1024,
    slices=512,
    width=0.004,
):
    """A head (a sphere) with ``strands`` of hair over a ground plane under a
    low sun: the strands are lines, cast as ribbons ``width`` wide (the
    pass's LineWidth) that shadow each other, the head and the ground:
    (renderer, window), not yet rendered."""
    from vtkmodules.vtkFiltersSources import vtkSphereSource

    head = vtkSphereSource()
    head.SetRadius(0.5)
    head.SetThetaResolution(64)
    head.SetPhiResolution(48)
    head.Update()
    renderer = vtkRenderer()
    renderer.AddActor(colored_actor(ground_plane(3.0), (0.82, 0.8, 0.74)))
    ground = renderer.GetActors().GetLastActor()
    ground.SetPosition(0.0, 0.0, -1.1)
    renderer.AddActor(colored_actor(head.GetOutput(), (0.92, 0.74, 0.62)))
    strands_actor = colored_actor(
        hair(seed=seed, strands=strands), (0.45, 0.28, 0.12), opacity=hair_opacity, ambient=0.2
    )
    strands_actor.GetProperty().SetLineWidth(1.5)
    strands_actor.GetProperty().SetSpecular(0.3)
    renderer.AddActor(strands_actor)
    add_sun(renderer, (2.0, -1.0, 1.6))
    window = _setup(renderer, size, resolution, slices)
    renderer.GetPass().SetLineWidth(width)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(1.2, -4.2, 1.0)
    camera.SetFocalPoint(0.0, 0.0, -0.15)
    camera.SetViewUp(0.0, 0.0, 1.0)
    renderer.ResetCameraClippingRange()
    return renderer, window


def write_png(window, path):
    """Write what `window` shows to a PNG file."""
    png_writer(window, path).Write()


def render_shadows_png(renderer, window, path):
    """Render a transmittance scene of this module into a PNG file and
    finalize its window; returns a line about its casters."""
    window.Render()
    write_png(window, path)
    p = transmittance_pass(renderer)
    summary = (
        f"{path}: {p.GetNumberOfCasterTriangles()} caster triangles, "
        f"{p.GetNumberOfOpacityGroups()} opacity groups"
    )
    window.Finalize()  # releases the pass's GL objects, its groups among them
    return summary


def checkerboard_texture(squares=12, pixels=32):
    """A vtkTexture of `squares` x `squares` colored checks (for backgrounds)."""
    from vtkmodules.vtkImagingSources import vtkImageCanvasSource2D
    from vtkmodules.vtkRenderingCore import vtkTexture

    n = squares * pixels
    canvas = vtkImageCanvasSource2D()
    canvas.SetScalarTypeToUnsignedChar()
    canvas.SetNumberOfScalarComponents(3)
    canvas.SetExtent(0, n - 1, 0, n - 1, 0, 0)
    colors = ((235, 235, 225), (40, 60, 110), (200, 70, 50), (240, 190, 60))
    for i in range(squares):
        for j in range(squares):
            canvas.SetDrawColor(*colors[(i + j) % 2 if (i // 3 + j // 3) % 2 else 2 + (i + j) % 2])
            canvas.FillBox(i * pixels, (i + 1) * pixels - 1, j * pixels, (j + 1) * pixels - 1)
    canvas.Update()
    texture = vtkTexture()
    texture.SetInputConnection(canvas.GetOutputPort())
    texture.InterpolateOn()
    return texture


def glass_scene(mesh_path, size=(800, 600), slices=512, absorption=(0.5, 1.5, 3.0), ior=1.33):
    """A closed mesh (e.g. CGAL's bunny00.off) as a refracting, absorbing object in
    front of a checkered wall: (renderer, window, glass actor), not yet rendered.
    The mesh is scaled to a height of 1; absorption is per unit of thickness."""
    from vtkmodules.vtkCommonTransforms import vtkTransform
    from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter

    mesh = read_mesh(mesh_path)
    b = mesh.GetBounds()
    scale = 1.0 / max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    place = vtkTransform()
    place.Scale(scale, scale, scale)
    place.Translate(-0.5 * (b[0] + b[1]), -0.5 * (b[2] + b[3]), -0.5 * (b[4] + b[5]))
    move = vtkTransformPolyDataFilter()
    move.SetInputData(mesh)
    move.SetTransform(place)
    move.Update()
    renderer = vtkRenderer()
    glass = colored_actor(move.GetOutput(), (0.9, 0.7, 0.3))
    renderer.AddActor(glass)
    wall = vtkPlaneSource()
    wall.SetOrigin(-1.6, -1.2, -1.0)
    wall.SetPoint1(1.6, -1.2, -1.0)
    wall.SetPoint2(-1.6, 1.2, -1.0)
    wall.Update()
    wall_actor = colored_actor(wall.GetOutput(), (1.0, 1.0, 1.0), ambient=0.6)
    wall_actor.SetTexture(checkerboard_texture())
    renderer.AddActor(wall_actor)
    refraction = vtkSlicemapRefractionPass()
    refraction.AddActor(glass)
    refraction.SetNumberOfSlices(slices)
    refraction.SetAbsorptionCoefficient(*absorption)
    refraction.SetIndexOfRefraction(ior)
    renderer.SetPass(refraction)
    renderer.SetBackground(0.2, 0.22, 0.25)
    window = offscreen_window(*size)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0.0, 0.0, 2.6)
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    camera.SetViewUp(0.0, 1.0, 0.0)
    renderer.ResetCameraClippingRange()
    return renderer, window, glass
