#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Voxelization time against resolution: GPU slicemap, exact CGAL reference and
vtkPolyDataToImageStencil on the same grid, in one run.

Prints a Markdown table: median seconds of the "voxelize" stage (input polydata
to finished vtkImageData, GL context creation excluded) over --repeat runs, the
GPU's stage breakdown, the peak resident memory each method added, and
agreement with the exact reference (voxels that differ).

    /usr/bin/python3 Testing/Benchmarks/benchmark_voxelize.py --data build/Data/meshes

Memory: the process's peak RSS (VmHWM) is reset before each method
(/proc/self/clear_refs) and read after it; the figure is peak minus the RSS
before, in MiB.
"""

import argparse
import os
import platform
import statistics
import sys
import time

import numpy as np
import vtk
from vtkmodules.util.numpy_support import vtk_to_numpy

import slicemap
from slicemap.scenes import read_mesh


def rss_mib(field):
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith(field + ":"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


def reset_peak():
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")
    except OSError:
        pass


def occupancy(image):
    return vtk_to_numpy(image.GetPointData().GetScalars())


def run_slicemap(cls, mesh, n, mode, keep):
    """Run a slicemap filter (kept across runs: one GL context)."""
    f = keep.get(cls)
    if f is None:
        f = keep[cls] = cls()
    f.SetInputData(mesh)
    f.SetDimensions(n, n, n)
    f.SetMode(mode)
    f.Modified()
    f.Update()
    stages = {f.GetStageName(i): f.GetStageSeconds(i) for i in range(f.GetNumberOfStages())}
    bounds = [0.0] * 6
    f.GetGridBounds(bounds)
    return stages["voxelize"], stages, occupancy(f.GetOutput()), bounds


def run_stencil(mesh, n, bounds):
    """vtkPolyDataToImageStencil + vtkImageStencilToImage on the same voxel centers."""
    t0 = time.perf_counter()
    spacing = [(bounds[2 * a + 1] - bounds[2 * a]) / n for a in range(3)]
    origin = [bounds[2 * a] + 0.5 * spacing[a] for a in range(3)]
    stencil = vtk.vtkPolyDataToImageStencil()
    stencil.SetInputData(mesh)
    stencil.SetOutputOrigin(origin)
    stencil.SetOutputSpacing(spacing)
    stencil.SetOutputWholeExtent(0, n - 1, 0, n - 1, 0, n - 1)
    image = vtk.vtkImageStencilToImage()
    image.SetInputConnection(stencil.GetOutputPort())
    image.SetInsideValue(1)
    image.SetOutsideValue(0)
    image.SetOutputScalarTypeToUnsignedChar()
    image.Update()
    return time.perf_counter() - t0, {}, occupancy(image.GetOutput()), bounds


def load(path, subdivisions):
    mesh = read_mesh(path)
    if subdivisions:
        loop = vtk.vtkLoopSubdivisionFilter()
        loop.SetInputData(mesh)
        loop.SetNumberOfSubdivisions(subdivisions)
        loop.Update()
        mesh = loop.GetOutput()
    result = vtk.vtkPolyData()
    result.ShallowCopy(mesh)
    return result


def gl_renderer():
    """The OpenGL renderer string of the context the voxelizer gets (names the card)."""
    window = slicemap.vtkSlicemapOffscreenWindow.NewRenderWindow()
    if window is None:
        return "none (no OpenGL context)"
    for line in window.ReportCapabilities().splitlines():
        if "renderer string" in line:
            return line.split(":", 1)[1].strip()
    return "unknown"


def print_rows(name, triangles, n, rows):
    """The table's rows of one mesh and size: rows[method] = (median seconds,
    GPU stages, volume, peak MiB, every run's seconds)."""
    reference = rows.get("exact", (None, None, None))[2]
    for method in ("gpu", "exact", "stencil"):
        if method not in rows:
            continue
        seconds, stages, volume, peak, times = rows[method]
        vs_stencil = f"{rows['stencil'][0] / seconds:.1f}x" if "stencil" in rows else "-"
        vs_exact = f"{rows['exact'][0] / seconds:.2f}x" if "exact" in rows else "-"
        breakdown = ""
        if method == "gpu":
            breakdown = " / ".join(
                f"{stages.get(s, 0.0):.3f}" for s in ("upload", "render", "readback", "unpack")
            )
        differ = str(int(np.count_nonzero(volume != reference))) if reference is not None else "-"
        spread = f" ({min(times):.3f}-{max(times):.3f})" if len(times) > 1 else ""
        print(
            f"| {name} | {triangles} | {n}^3 | {method} | {seconds:.3f}{spread} | "
            f"{vs_stencil}"
            f" | {vs_exact} | {breakdown} | {peak:.0f} | {differ} |"
        )
        sys.stdout.flush()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", default="build/Data/meshes", help="folder of CGAL's meshes")
    parser.add_argument("--sizes", type=int, nargs="+", default=[64, 128, 256, 512, 1024])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--mode", choices=["solid", "surface"], default="solid")
    parser.add_argument(
        "--stencil-max",
        type=int,
        default=512,
        help="largest resolution to run vtkPolyDataToImageStencil at",
    )
    parser.add_argument("--exact-max", type=int, default=1024)
    args = parser.parse_args()

    mode = (
        slicemap.vtkSlicemapVoxelizer.SOLID
        if args.mode == "solid"
        else slicemap.vtkSlicemapVoxelizer.SURFACE
    )
    meshes = [
        ("bunny00", load(os.path.join(args.data, "bunny00.off"), 0)),
        ("bunny00 x16 (Loop 2)", load(os.path.join(args.data, "bunny00.off"), 2)),
    ]
    print(f"# Voxelization benchmark ({args.mode}), {time.strftime('%Y-%m-%d')}")
    print(
        f"machine: {platform.node()}, {os.cpu_count()} cores, load average "
        f"{os.getloadavg()[0]:.1f} at the start; GL renderer: {gl_renderer()}"
    )
    print(
        f"median of {args.repeat} runs, seconds of the 'voxelize' stage; memory = peak RSS "
        "added, MiB; differ = voxels unlike the exact reference\n"
    )
    print(
        "| mesh | triangles | grid | method | seconds | vs stencil | vs exact | "
        "GPU stages (upload / render / readback / unpack) | memory MiB | differ |"
    )
    print("|---|---:|---|---|---:|---:|---:|---|---:|---:|")
    keep = {}
    # warm up: the GL context and shaders are built once, outside the timings
    run_slicemap(slicemap.vtkSlicemapVoxelizer, meshes[0][1], 16, mode, keep)
    for name, mesh in meshes:
        triangles = mesh.GetNumberOfPolys()
        for n in args.sizes:
            rows = {}
            methods = [("gpu", slicemap.vtkSlicemapVoxelizer)]
            if n <= args.exact_max:
                methods.append(("exact", slicemap.vtkSlicemapExactVoxelizer))
            bounds = None
            for method, voxelizer in methods:
                times, peak = [], 0.0
                for _ in range(args.repeat):
                    before = rss_mib("VmRSS")
                    reset_peak()
                    seconds, stages, volume, bounds = run_slicemap(voxelizer, mesh, n, mode, keep)
                    peak = max(peak, rss_mib("VmHWM") - before)
                    times.append(seconds)
                rows[method] = (statistics.median(times), stages, volume, peak, times)
            if n <= args.stencil_max and args.mode == "solid":
                times, peak = [], 0.0
                for _ in range(args.repeat):
                    before = rss_mib("VmRSS")
                    reset_peak()
                    seconds, stages, volume, _ = run_stencil(mesh, n, bounds)
                    peak = max(peak, rss_mib("VmHWM") - before)
                    times.append(seconds)
                rows["stencil"] = (statistics.median(times), {}, volume, peak, times)
            print_rows(name, triangles, n, rows)
            for method in rows:
                rows[method] = None


if __name__ == "__main__":
    main()
