#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""GPU solid voxelization: the nonzero fill rule against parity, same grid, same run.

Prints a Markdown table: median seconds of the "voxelize" stage (input polydata
to finished vtkImageData, GL context creation excluded) over --repeat runs for
each fill rule, their ratio against the goal, the GPU stages (render /
readback; nonzero's readback includes summing the signed crossings on the
CPU) and the voxels where the two rules differ. Scenes:

- the bunny of benchmark_voxelize.py: CGAL's bunny00 after two Loop
  subdivisions (1.2M triangles, one closed component; goal: within 1.1x);
- 1000 overlapping closed parts, not booleaned (spheres made ellipsoids,
  randomly placed and rotated; 1M triangles in all; goal: within 3x).

    /usr/bin/python3 Testing/Benchmarks/benchmark_fill.py --data build/Data/meshes
"""

import argparse
import os
import platform
import statistics
import sys
import time

import numpy as np
import vtk
from benchmark_voxelize import gl_renderer  # the script's folder is on sys.path
from vtkmodules.util.numpy_support import vtk_to_numpy

import slicemap
from slicemap.scenes import read_mesh


def bunny(data):
    loop = vtk.vtkLoopSubdivisionFilter()
    loop.SetInputData(read_mesh(os.path.join(data, "bunny00.off")))
    loop.SetNumberOfSubdivisions(2)
    loop.Update()
    mesh = vtk.vtkPolyData()
    mesh.ShallowCopy(loop.GetOutput())
    return mesh


def parts(count, triangles, seed=2006):
    """`count` closed ellipsoids of about triangles / count triangles each in a
    box where they overlap (every part meets several others)."""
    rng = np.random.default_rng(seed)
    sphere = vtk.vtkSphereSource()
    # 2 theta (phi - 2) triangles a sphere: at least triangles / count
    each = triangles / count
    phi = max(4, int((each / 4.0) ** 0.5) + 2)
    sphere.SetThetaResolution(max(3, int(-(-each // (2 * (phi - 2))))))
    sphere.SetPhiResolution(phi)
    sphere.Update()
    append = vtk.vtkAppendPolyData()
    side = count ** (1.0 / 3.0)
    for _ in range(count):
        transform = vtk.vtkTransform()
        transform.Translate(*rng.uniform(0.0, side, 3))
        transform.RotateWXYZ(rng.uniform(0, 360), *rng.uniform(-1, 1, 3))
        transform.Scale(*rng.uniform(0.6, 2.0, 3))
        move = vtk.vtkTransformPolyDataFilter()
        move.SetInputData(sphere.GetOutput())
        move.SetTransform(transform)
        move.Update()
        part = vtk.vtkPolyData()
        part.ShallowCopy(move.GetOutput())
        append.AddInputData(part)
    append.Update()
    mesh = vtk.vtkPolyData()
    mesh.ShallowCopy(append.GetOutput())
    return mesh


def run(voxelizer, mesh, n, rule):
    voxelizer.SetInputData(mesh)
    voxelizer.SetDimensions(n, n, n)
    voxelizer.SetModeToSolid()
    voxelizer.SetFillRule(rule)
    voxelizer.Modified()
    voxelizer.Update()
    stages = {
        voxelizer.GetStageName(i): voxelizer.GetStageSeconds(i)
        for i in range(voxelizer.GetNumberOfStages())
    }
    volume = vtk_to_numpy(voxelizer.GetOutput().GetPointData().GetScalars()).copy()
    return stages, volume


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="build/Data/meshes", help="folder of CGAL's meshes")
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--parts", type=int, default=1000)
    parser.add_argument(
        "--triangles", type=int, default=1000000, help="triangles of the parts scene, in all"
    )
    args = parser.parse_args()

    scenes = [
        ("bunny00 x16 (Loop 2)", 1, bunny(args.data), 1.1),
        (f"{args.parts} overlapping parts", args.parts, parts(args.parts, args.triangles), 3.0),
    ]
    print(f"# Fill rules on the GPU, {time.strftime('%Y-%m-%d')}")
    print(f"machine: {platform.node()}, {os.cpu_count()} cores; GL renderer: {gl_renderer()}")
    print(
        f"median of {args.repeat} runs (the rules alternating), seconds of the 'voxelize' "
        f"stage at {args.size}^3; stages (of the last run): render / readback (nonzero: with "
        "the CPU sum of the crossings)\n"
    )
    print(
        "| scene | parts | triangles | parity s | nonzero s | nonzero / parity | goal | "
        "parity stages | nonzero stages | voxels where they differ |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---|---|---:|")
    voxelizer = slicemap.vtkSlicemapVoxelizer()
    run(voxelizer, scenes[0][2], 16, voxelizer.PARITY)  # the GL context and shaders, untimed
    run(voxelizer, scenes[0][2], 16, voxelizer.NONZERO)
    for name, count, mesh, goal in scenes:
        # the rules alternate, so that a change in the machine's load hits both
        times = {voxelizer.PARITY: [], voxelizer.NONZERO: []}
        rows = {}
        for _ in range(args.repeat):
            for rule in times:
                stages, volume = run(voxelizer, mesh, args.size, rule)
                times[rule].append(stages["voxelize"])
                rows[rule] = (statistics.median(times[rule]), stages, volume)
        parity, nonzero = rows[voxelizer.PARITY], rows[voxelizer.NONZERO]
        ratio = nonzero[0] / parity[0]

        def breakdown(stages):
            return " / ".join(f"{stages.get(s, 0.0):.3f}" for s in ("render", "readback"))

        differ = int(np.count_nonzero(parity[2] != nonzero[2]))
        print(
            f"| {name} | {count} | {mesh.GetNumberOfPolys()} | {parity[0]:.3f} | "
            f"{nonzero[0]:.3f} | {ratio:.2f}x | {goal:.1f}x{'' if ratio <= goal else ' (missed)'}"
            f" | {breakdown(parity[1])} | {breakdown(nonzero[1])} | {differ} |"
        )
        sys.stdout.flush()


if __name__ == "__main__":
    main()
