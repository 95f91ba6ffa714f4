#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Surface attributes: conservative voxelization with an RGB point colour
carried into the shell voxels, against the plain conservative voxelization,
same grid, same run.

Prints a Markdown table: median seconds of the "voxelize" stage (input polydata
to finished vtkImageData, GL context creation excluded) over --repeat runs
(plain and with attributes alternating), for each reduction, the ratio (goal:
at most 2x) and the "attributes" stage alone. Scene: the bunny of
benchmark_fill.py (CGAL's bunny00 after two Loop subdivisions, 1.2M triangles)
with a colour per vertex from its coordinates.

    /usr/bin/python3 Testing/Benchmarks/benchmark_attributes.py --data build/Data/meshes
"""

import argparse
import os
import platform
import statistics
import sys
import time

import numpy as np
from benchmark_fill import bunny  # the script's folder is on sys.path
from benchmark_voxelize import gl_renderer
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import slicemap

GOAL = 2.0


def coloured(mesh):
    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    low, high = points.min(axis=0), points.max(axis=0)
    colour = numpy_to_vtk(np.round(255 * (points - low) / (high - low)).astype(np.uint8), deep=True)
    colour.SetName("Colour")
    mesh.GetPointData().AddArray(colour)
    return mesh


def run(voxelizer, mesh, n, reduction):
    """Stages of one conservative update; `reduction` None: no attributes."""
    voxelizer.SetInputData(mesh)
    voxelizer.SetDimensions(n, n, n)
    voxelizer.SetModeToConservative()
    voxelizer.RemoveAllAttributeArrays()
    if reduction is not None:
        voxelizer.AddAttributeArray("Colour")
        voxelizer.SetAttributeReduction(reduction)
    voxelizer.Modified()
    voxelizer.Update()
    return {
        voxelizer.GetStageName(i): voxelizer.GetStageSeconds(i)
        for i in range(voxelizer.GetNumberOfStages())
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="build/Data/meshes", help="folder of CGAL's meshes")
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--backend", choices=["exact", "gpu"], default="exact")
    args = parser.parse_args()

    mesh = coloured(bunny(args.data))
    voxelizer = (
        slicemap.vtkSlicemapExactVoxelizer()
        if args.backend == "exact"
        else slicemap.vtkSlicemapVoxelizer()
    )
    run(voxelizer, mesh, 16, None)  # a GL context and shaders, untimed
    reductions = {"plain": None, "mean": voxelizer.ATTRIBUTE_MEAN, "area": voxelizer.ATTRIBUTE_AREA}
    times = {name: [] for name in reductions}
    attribute_times = {name: [] for name in reductions}
    for _ in range(args.repeat):
        for name, reduction in reductions.items():  # alternating: load changes hit all
            stages = run(voxelizer, mesh, args.size, reduction)
            times[name].append(stages["voxelize"])
            attribute_times[name].append(stages.get("attributes", 0.0))
    shell = int(np.count_nonzero(vtk_to_numpy(voxelizer.GetOutput().GetPointData().GetScalars())))

    print(f"# Surface attributes, {time.strftime('%Y-%m-%d')}")
    print(
        f"machine: {platform.node()}, {os.cpu_count()} cores, load {os.getloadavg()[0]:.2f}; "
        f"backend {args.backend}; GL renderer: {gl_renderer()}"
    )
    print(
        f"bunny00 x16 (Loop 2), {mesh.GetNumberOfPolys()} triangles, one RGB point array, "
        f"{args.size}^3, conservative ({shell} voxels); median of {args.repeat} runs, seconds "
        "of the 'voxelize' stage\n"
    )
    print("| reduction | voxelize s | attributes stage s | / plain | goal |")
    print("|---|---:|---:|---:|---:|")
    plain = statistics.median(times["plain"])
    for name in reductions:
        total = statistics.median(times[name])
        ratio = total / plain
        missed = "" if ratio <= GOAL or name == "plain" else " (missed)"
        print(
            f"| {name} | {total:.3f} | {statistics.median(attribute_times[name]):.3f} | "
            f"{ratio:.2f}x | {GOAL:.1f}x{missed} |"
        )
    sys.stdout.flush()


if __name__ == "__main__":
    main()
