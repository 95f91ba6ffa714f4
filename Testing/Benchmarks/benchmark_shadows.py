#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Frame time of transmittance shadows (vtkSlicemapTransmittancePass) against
vtkShadowMapPass (opaque hard shadows) and no shadows, on the same scene, in one
run; and the accuracy and cost of per-texel slice fitting (AdaptiveSlices).

The scene: CGAL's bunny00 Loop-subdivided twice (1.2M triangles) over a ground
plane, one directional light that turns by a degree every frame (so both
passes rebuild their maps every frame). Prints a Markdown table: median
seconds a frame (Render() until the GPU finished) over --frames frames after
two warm-up frames, the ratio to vtkShadowMapPass, and for the transmittance
pass the split between slicemap construction ("bake") and shading, measured
in a second run with SynchronizeTimings on; with and without AdaptiveSlices.

Then the accuracy table: receiver points (--points, uniformly on the scene's
surfaces, fixed seed) of the tree demo (4000 leaf quads) and of the bunny
scene, their blocker counts as the shading computes them
(ComputeBlockerCounts), the fraction with a wrong count at equal slice counts,
with and without fitting, against two exact counts (vtkModifiedBSPTree's
crossings): "vs ray", the surfaces between the light and the point (its own
excepted, within 1e-6 of the scene's size), which the map's columns also
miss or add near edges; "vs column", the crossings of the point's column (the
texel center's line the shading samples) before the slice coordinate Bias
before the point's: what the slices alone get wrong (blockers merged in one
slice, or moved across the Bias threshold by their slice).

    /usr/bin/python3 Testing/Benchmarks/benchmark_shadows.py --data build/Data/meshes
"""

import argparse
import math
import os
import platform
import statistics
import sys
import time

import vtk

import slicemap
from slicemap.picture import offscreen_window

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_voxelize import load  # noqa: E402


def load_scene(path, subdivisions):
    mesh = load(path, subdivisions)
    b = mesh.GetBounds()
    size = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    place = vtk.vtkTransform()
    place.Scale(1 / size, 1 / size, 1 / size)
    place.Translate(-0.5 * (b[0] + b[1]), -0.5 * (b[2] + b[3]), -b[4])
    move = vtk.vtkTransformPolyDataFilter()
    move.SetInputData(mesh)
    move.SetTransform(place)
    move.Update()
    bunny = vtk.vtkPolyData()
    bunny.ShallowCopy(move.GetOutput())
    ground = vtk.vtkPlaneSource()
    ground.SetOrigin(-1.5, -1.5, 0)
    ground.SetPoint1(1.5, -1.5, 0)
    ground.SetPoint2(-1.5, 1.5, 0)
    ground.Update()
    return bunny, ground.GetOutput()


def build(method, meshes, size, resolution, slices):
    renderer = vtk.vtkRenderer()
    for mesh, color in zip(meshes, ((0.85, 0.6, 0.35), (0.9, 0.9, 0.9))):
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputData(mesh)
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(*color)
        renderer.AddActor(actor)
    light = vtk.vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPositional(False)
    light.SetFocalPoint(0, 0, 0)
    renderer.AddLight(light)
    shadow_pass = None
    if method == "vtkShadowMapPass":
        shadow_pass = vtk.vtkShadowMapPass()
        shadow_pass.GetShadowMapBakerPass().SetResolution(resolution)
        passes = vtk.vtkRenderPassCollection()
        passes.AddItem(shadow_pass.GetShadowMapBakerPass())
        passes.AddItem(shadow_pass)
        sequence = vtk.vtkSequencePass()
        sequence.SetPasses(passes)
        camera_pass = vtk.vtkCameraPass()
        camera_pass.SetDelegatePass(sequence)
        renderer.SetPass(camera_pass)
    elif method.startswith("transmittance"):
        shadow_pass = slicemap.vtkSlicemapTransmittancePass()
        shadow_pass.SetResolution(resolution)
        shadow_pass.SetNumberOfSlices(slices)
        shadow_pass.SetSynchronizeTimings(method.endswith("split"))
        shadow_pass.SetAdaptiveSlices("fitted" in method)
        renderer.SetPass(shadow_pass)
    window = offscreen_window(*size)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(1.5, -2.5, 1.6)
    camera.SetFocalPoint(0, 0, 0.35)
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCameraClippingRange()
    return renderer, window, light, shadow_pass


def measure(method, meshes, args):
    renderer, window, light, shadow_pass = build(
        method, meshes, tuple(args.size), args.resolution, args.slices
    )
    times, bake, shade = [], [], []
    for frame in range(args.frames + 2):
        a = math.radians(30 + frame)
        light.SetPosition(math.cos(a), math.sin(a), 1.5)
        t0 = time.perf_counter()
        window.Render()
        window.WaitForCompletion()
        times.append(time.perf_counter() - t0)
        if method.endswith("split"):
            bake.append(shadow_pass.GetBakeSeconds())
            shade.append(shadow_pass.GetShadeSeconds())
    if args.picture_prefix:
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(window)
        grab.ReadFrontBufferOff()
        writer = vtk.vtkPNGWriter()
        writer.SetFileName(f"{args.picture_prefix}{method.replace(' ', '-')}.png")
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()
    window.Finalize()
    median = lambda v: statistics.median(v[2:]) if len(v) > 2 else float("nan")  # noqa: E731
    spread = (min(times[2:]), max(times[2:])) if len(times) > 2 else (float("nan"),) * 2
    return median(times), median(bake), median(shade), spread


def surface_points(mesh, count, seed):
    """`count` points uniformly on the triangles of `mesh` (area-weighted)."""
    import random

    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputData(mesh)
    triangles.Update()
    tri = triangles.GetOutput()
    rng = random.Random(seed)
    corners, areas = [], []
    for c in range(tri.GetNumberOfCells()):
        ids = tri.GetCell(c).GetPointIds()
        p = [tri.GetPoint(ids.GetId(k)) for k in range(3)]
        corners.append(p)
        areas.append(vtk.vtkTriangle.TriangleArea(*p))
    points = vtk.vtkPoints()
    for p in rng.choices(corners, weights=areas, k=count):
        u, v = rng.random(), rng.random()
        if u + v > 1:
            u, v = 1 - u, 1 - v
        points.InsertNextPoint(
            [p[0][k] + u * (p[1][k] - p[0][k]) + v * (p[2][k] - p[0][k]) for k in range(3)]
        )
    return tri, points


def column_space(matrix, x):
    h = matrix.MultiplyPoint((x[0], x[1], x[2], 1.0))
    return [h[k] / h[3] for k in range(3)]


def exact_blockers(tree, points, direction, size, to_column, bias):
    """For each point: the surfaces crossed from far along -direction to it,
    its own excepted (1e-6 of the scene's size), and the crossings of its
    column (the texel center's line, as the shading samples it) in front of
    the slice coordinate Bias before the point's."""
    on_ray, on_column = [], []
    to_world = vtk.vtkMatrix4x4()
    vtk.vtkMatrix4x4.Invert(to_column, to_world)
    hits, cells = vtk.vtkPoints(), vtk.vtkIdList()
    for i in range(points.GetNumberOfPoints()):
        p = points.GetPoint(i)
        tree.IntersectWithLine(
            [p[k] - 10 * size * direction[k] for k in range(3)], p, 0.0, hits, cells
        )
        on_ray.append(
            sum(
                math.dist(hits.GetPoint(h), p) > 1e-6 * size
                for h in range(hits.GetNumberOfPoints())
            )
        )
        u, v, z = column_space(to_column, p)
        q = to_world.MultiplyPoint((math.floor(u) + 0.5, math.floor(v) + 0.5, z, 1.0))
        q = [q[k] / q[3] for k in range(3)]
        tree.IntersectWithLine(
            [q[k] - 10 * size * direction[k] for k in range(3)],
            [q[k] + 10 * size * direction[k] for k in range(3)],
            0.0,
            hits,
            cells,
        )
        on_column.append(
            sum(
                column_space(to_column, hits.GetPoint(h))[2] < z - bias
                for h in range(hits.GetNumberOfPoints())
            )
        )
    return on_ray, on_column


def accuracy(name, renderer, window, args):
    """Rows of the accuracy table for a scene: its casters merged, receiver
    points on them, wrong-count fractions per slice count, fitted or not."""
    merged = vtk.vtkAppendPolyData()
    actors = renderer.GetActors()
    actors.InitTraversal()
    for _ in range(actors.GetNumberOfItems()):
        actor = actors.GetNextActor()
        move = vtk.vtkTransformPolyDataFilter()
        move.SetInputData(actor.GetMapper().GetInput())
        transform = vtk.vtkTransform()
        transform.SetMatrix(actor.GetMatrix())
        move.SetTransform(transform)
        merged.AddInputConnection(move.GetOutputPort())
    merged.Update()
    mesh, points = surface_points(merged.GetOutput(), args.points, 5)
    b = mesh.GetBounds()
    size = math.dist(b[0::2], b[1::2])
    tree = vtk.vtkModifiedBSPTree()
    tree.SetDataSet(mesh)
    tree.BuildLocator()
    shadow_pass = renderer.GetPass()
    rows = []
    for slices in args.accuracy_slices:
        shadow_pass.SetNumberOfSlices(slices)
        wrong = {}
        for fitted in (False, True):
            shadow_pass.SetAdaptiveSlices(fitted)
            window.Render()
            light = shadow_pass.GetShadowingLight(0)
            d = [f - e for f, e in zip(light.GetFocalPoint(), light.GetPosition())]
            d = [x / math.sqrt(sum(y * y for y in d)) for x in d]
            counts = vtk.vtkIntArray()
            shadow_pass.ComputeBlockerCounts(window, 0, points, counts)
            to_column = vtk.vtkMatrix4x4()
            shadow_pass.GetWorldToColumnMatrix(0, to_column)
            ray, column = exact_blockers(tree, points, d, size, to_column, shadow_pass.GetBias())
            on_map = [i for i in range(len(ray)) if counts.GetValue(i) >= 0]
            n = len(on_map)
            wrong[fitted] = (
                sum(counts.GetValue(i) != ray[i] for i in on_map) / n,
                sum(counts.GetValue(i) != column[i] for i in on_map) / n,
                sum(ray[i] > 0 for i in on_map) / n,
            )
        rows.append((name, slices, wrong))
    return rows


def print_accuracy(rows, args):
    print(
        f"\nAccuracy: {args.points} receiver points on each scene's surfaces, "
        f"{args.resolution}^2 maps, default Bias (1.5 slices)\n"
    )
    print(
        "| scene | slices | shadowed points | wrong vs ray | wrong vs ray, fitted | "
        "wrong vs column | wrong vs column, fitted |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, slices, wrong in rows:
        print(
            f"| {name} | {slices} | {wrong[False][2]:.1%} | {wrong[False][0]:.2%} | "
            f"{wrong[True][0]:.2%} | {wrong[False][1]:.2%} | {wrong[True][1]:.2%} |"
        )


def accuracy_rows(meshes, args):
    from slicemap import effects

    rows = []
    renderer, window = effects.tree_scene(size=(320, 240), resolution=args.resolution)
    rows += accuracy("tree (4000 leaf quads)", renderer, window, args)
    window.Finalize()
    renderer, window, light, _ = build("transmittance", meshes, (320, 240), args.resolution, 256)
    light.SetPosition(math.cos(math.radians(30)), math.sin(math.radians(30)), 1.5)
    rows += accuracy("bunny + ground", renderer, window, args)
    window.Finalize()
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", default="build/Data/meshes", help="folder of CGAL's meshes")
    parser.add_argument("--mesh", default="bunny00")
    parser.add_argument("--subdivisions", type=int, default=2)
    parser.add_argument("--frames", type=int, default=10)
    parser.add_argument("--size", type=int, nargs=2, default=(800, 600))
    parser.add_argument("--resolution", type=int, default=1024, help="shadow map side")
    parser.add_argument("--slices", type=int, default=256, help="slicemap slices")
    parser.add_argument("--picture-prefix", default="", help="write each method's last frame")
    parser.add_argument("--points", type=int, default=4000, help="receiver points (accuracy)")
    parser.add_argument("--accuracy-slices", type=int, nargs="+", default=(64, 256))
    parser.add_argument(
        "--accuracy-subdivisions",
        type=int,
        default=0,
        help="Loop subdivisions of the accuracy table's bunny",
    )
    args = parser.parse_args()
    load = os.getloadavg()[0]
    meshes = load_scene(os.path.join(args.data, args.mesh + ".off"), args.subdivisions)
    triangles = sum(m.GetNumberOfCells() for m in meshes)
    methods = [
        "no shadows",
        "vtkShadowMapPass",
        "transmittance",
        "transmittance split",
        "transmittance fitted",
        "transmittance fitted split",
    ]
    results = {m: measure(m, meshes, args) for m in methods}
    reference = results["vtkShadowMapPass"][0]
    print(
        f"Scene: {args.mesh} (Loop x{args.subdivisions}) + ground, {triangles} triangles; "
        f"{args.size[0]}x{args.size[1]} window, {args.resolution}^2 maps, "
        f"{args.slices} slices; {platform.node()}, {os.cpu_count()} CPUs, load average "
        f"{load:.1f} at the start; seconds: median (min-max) of {args.frames} frames\n"
    )
    print("| method | seconds a frame | vs vtkShadowMapPass | bake (slicemaps) | shade |")
    print("|---|---:|---:|---:|---:|")
    for m in (m for m in methods if not m.endswith("split")):
        seconds = results[m][0]
        bake = shade = ""
        if m.startswith("transmittance"):
            bake = f"{results[m + ' split'][1]:.3f}"
            shade = f"{results[m + ' split'][2]:.3f}"
        low, high = results[m][3]
        print(
            f"| {m} | {seconds:.3f} ({low:.3f}-{high:.3f}) | {seconds / reference:.2f}x | "
            f"{bake} | {shade} |"
        )
    small = load_scene(os.path.join(args.data, args.mesh + ".off"), args.accuracy_subdivisions)
    print_accuracy(accuracy_rows(small, args), args)


if __name__ == "__main__":
    main()
