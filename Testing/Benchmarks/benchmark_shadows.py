#!/usr/bin/python3
"""Frame time of transmittance shadows (vtkSlicemapTransmittancePass) against
vtkShadowMapPass (opaque hard shadows) and no shadows, on the same scene, in one run.

The scene: CGAL's bunny00 Loop-subdivided twice (1.2M triangles) over a ground
plane, one directional light that turns by a degree every frame (so both
passes rebuild their maps every frame). Prints a Markdown table: median
seconds a frame (Render() until the GPU finished) over --frames frames after
two warm-up frames, the ratio to vtkShadowMapPass, and for the transmittance
pass the split between slicemap construction ("bake") and shading, measured
in a second run with SynchronizeTimings on.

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
        method, meshes, tuple(args.size), args.resolution, args.slices)
    times, bake, shade = [], [], []
    for frame in range(args.frames + 2):
        a = math.radians(30 + frame)
        light.SetPosition(math.cos(a), math.sin(a), 1.5)
        t0 = time.perf_counter()
        window.Render()
        window.WaitForCompletion()
        times.append(time.perf_counter() - t0)
        if method == "transmittance split":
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
    args = parser.parse_args()
    load = os.getloadavg()[0]
    meshes = load_scene(os.path.join(args.data, args.mesh + ".off"), args.subdivisions)
    triangles = sum(m.GetNumberOfCells() for m in meshes)
    methods = ["no shadows", "vtkShadowMapPass", "transmittance", "transmittance split"]
    results = {m: measure(m, meshes, args) for m in methods}
    reference = results["vtkShadowMapPass"][0]
    print(f"Scene: {args.mesh} (Loop x{args.subdivisions}) + ground, {triangles} triangles; "
          f"{args.size[0]}x{args.size[1]} window, {args.resolution}^2 maps, "
          f"{args.slices} slices; {platform.node()}, {os.cpu_count()} CPUs, load average "
          f"{load:.1f} at the start; seconds: median (min-max) of {args.frames} frames\n")
    print("| method | seconds a frame | vs vtkShadowMapPass | bake (slicemaps) | shade |")
    print("|---|---:|---:|---:|---:|")
    for m in methods[:3]:
        seconds = results[m][0]
        bake = shade = ""
        if m == "transmittance":
            bake = f"{results['transmittance split'][1]:.3f}"
            shade = f"{results['transmittance split'][2]:.3f}"
        low, high = results[m][3]
        print(f"| {m} | {seconds:.3f} ({low:.3f}-{high:.3f}) | {seconds / reference:.2f}x | "
              f"{bake} | {shade} |")


if __name__ == "__main__":
    main()
