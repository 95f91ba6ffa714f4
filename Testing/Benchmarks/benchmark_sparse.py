#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Sparse .vdb output at high resolution: the GPU slicemap and the exact
backend (what --backend auto picks on a software renderer) written tile by
tile into an OpenVDB grid (vtkSlicemapOpenVDBWriter fed by the voxelizer),
side by side with OpenVDB's own meshToLevelSet (pyopenvdb's
FloatGrid.createLevelSetFromPolygons) at the same voxel size.

Prints a Markdown table: seconds (polydata to finished file; meshToLevelSet:
to the grid in memory plus its file), peak resident memory of the process
during that step (VmHWM after resetting it, so the mesh and the libraries
are in it), file size and active voxels. Each row runs once, in a fresh
process (``--worker``), so that one row's memory does not inflate the next.

    xvfb-run -a /usr/bin/python3 Testing/Benchmarks/benchmark_sparse.py --data build/Data/meshes

The mesh is bunny00 Loop-subdivided twice (as benchmark_voxelize.py does),
unless --subdivisions says otherwise; --rows picks rows by name.
"""

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time

ROWS = [  # name, method, mode, n
    ("solid 1024", "slicemap", "solid", 1024),
    ("exact solid 1024", "exact", "solid", 1024),
    ("conservative 1024", "slicemap", "conservative", 1024),
    ("exact conservative 1024", "exact", "conservative", 1024),
    ("levelset 1024", "levelset", None, 1024),
    ("solid 2048", "slicemap", "solid", 2048),
    ("exact solid 2048", "exact", "solid", 2048),
    ("conservative 2048", "slicemap", "conservative", 2048),
    ("exact conservative 2048", "exact", "conservative", 2048),
    ("surface 2048", "slicemap", "surface", 2048),
    ("levelset 2048", "levelset", None, 2048),
    ("solid 4096", "slicemap", "solid", 4096),
    ("exact solid 4096", "exact", "solid", 4096),
    ("conservative 4096", "slicemap", "conservative", 4096),
    ("exact conservative 4096", "exact", "conservative", 4096),
    ("levelset 4096", "levelset", None, 4096),
    ("surface 8192", "slicemap", "surface", 8192),
]


def reset_peak():
    with open("/proc/self/clear_refs", "w") as refs:
        refs.write("5")


def run_slicemap(mesh, mode, n, path, exact=False):
    import slicemap
    from slicemap.pipeline import MODES, update
    from slicemap.vtkIOSlicemapOpenVDB import vtkSlicemapOpenVDBWriter

    voxelizer = slicemap.vtkSlicemapExactVoxelizer() if exact else slicemap.vtkSlicemapVoxelizer()
    voxelizer.SetInputData(mesh)
    voxelizer.SetDimensions(n, n, n)
    voxelizer.SetMode(MODES[mode])
    voxelizer.SetFillRuleToParity()
    writer = vtkSlicemapOpenVDBWriter()
    writer.SetInputConnection(voxelizer.GetOutputPort())
    writer.SetFileName(path)
    update(writer, run=writer.Write)
    stages = {
        voxelizer.GetStageName(i): round(voxelizer.GetStageSeconds(i), 2)
        for i in range(voxelizer.GetNumberOfStages())
    }
    bounds = [0.0] * 6
    voxelizer.GetGridBounds(bounds)
    return writer.GetNumberOfActiveVoxels(), stages, bounds


def run_levelset(mesh, n, path):
    """meshToLevelSet (narrow band of 3 voxels each side) on the voxel size of
    the slicemap grid of the same n."""
    import numpy as np
    import pyopenvdb as vdb
    from vtkmodules.util.numpy_support import vtk_to_numpy

    import slicemap

    probe = slicemap.vtkSlicemapVoxelizer()  # the same bounds (padding) as the slicemap rows
    probe.SetInputData(mesh)
    probe.SetDimensions(n, n, n)
    probe.UpdateInformation()
    spacing = probe.GetOutputInformation(0).Get(probe.GetOutput().SPACING())
    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float32)
    triangles = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3).astype(np.int32)
    transform = vdb.createLinearTransform(voxelSize=max(spacing))
    grid = vdb.FloatGrid.createLevelSetFromPolygons(
        points, triangles=triangles, transform=transform
    )
    vdb.write(path, grids=[grid])
    return grid.activeVoxelCount(), {}, None


def worker(args):
    from benchmark_voxelize import load, rss_mib  # the script's folder is on sys.path

    mesh = load(os.path.join(args.data, "bunny00.off"), args.subdivisions)
    triangles = mesh.GetNumberOfPolys()
    with tempfile.TemporaryDirectory(dir=args.temp) as folder:
        path = os.path.join(folder, "out.vdb")
        reset_peak()
        before = rss_mib("VmRSS")
        t0 = time.perf_counter()
        if args.worker == "levelset":
            active, stages, _ = run_levelset(mesh, args.n, path)
        else:
            active, stages, _ = run_slicemap(
                mesh, args.mode, args.n, path, exact=args.worker == "exact"
            )
        seconds = time.perf_counter() - t0
        peak = rss_mib("VmHWM")
        size = os.path.getsize(path)
    print(
        json.dumps(
            {
                "seconds": seconds,
                "peak": peak,
                "before": before,
                "size": size,
                "active": active,
                "stages": stages,
                "triangles": triangles,
            }
        )
    )


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="build/Data/meshes")
    parser.add_argument("--subdivisions", type=int, default=2)
    parser.add_argument("--rows", nargs="*", help="names of the rows to run (default all)")
    parser.add_argument("--temp", default=None, help="folder for the files written")
    parser.add_argument("--worker", help=argparse.SUPPRESS)
    parser.add_argument("--mode", help=argparse.SUPPRESS)
    parser.add_argument("--n", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        return worker(args)
    rows = [row for row in ROWS if not args.rows or row[0] in args.rows]
    print(
        f"machine: {platform.node()} ({os.cpu_count()} cores, shared), Mesa llvmpipe; "
        f"bunny00, Loop x{args.subdivisions}; each row once, in its own process"
    )
    print("| row | method | seconds | peak RSS MiB (before) | file MiB | active voxels | stages |")
    print("|---|---|---|---|---|---|---|")
    for name, method, mode, n in rows:
        command = [
            sys.executable,
            __file__,
            "--data",
            args.data,
            "--worker",
            method,
            "--n",
            str(n),
            "--subdivisions",
            str(args.subdivisions),
        ]
        command += ["--mode", mode] if mode else []
        command += ["--temp", args.temp] if args.temp else []
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            print(f"| {name} | {method} | failed: {done.stderr.strip().splitlines()[-1:]} |||||")
            continue
        r = json.loads(done.stdout.strip().splitlines()[-1])
        label = {"slicemap": "slicemap tiles", "exact": "exact tiles"}.get(
            method, "meshToLevelSet (band 3)"
        )
        print(
            f"| {name} | {label} | {r['seconds']:.2f} | {r['peak']:.0f} ({r['before']:.0f}) "
            f"| {r['size'] / 2**20:.1f} | {r['active']:,} | {r['stages']} |",
            flush=True,
        )


if __name__ == "__main__":
    main()
