#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Exact backend solid voxelization: the nonzero fill rule against parity.

Prints a Markdown table: for each grid size (cubic voxels, N along the
longest side), the median seconds over --repeat runs of the exact backend's
"query" stage (crossings and fill: what the fill rule changes) for each rule,
their ratio against the goal (1.5x), the median whole run (polydata to
finished .vdb, tile by tile as `slicemap voxelize -o x.vdb` writes it, so
that 4096^3 fits in memory) and the active voxels (the same for both rules
on a closed mesh). The rules alternate run by run so that both see the same
load. The mesh is CGAL's bunny00 Loop-subdivided twice (1.2M triangles), as
benchmark_voxelize.py builds it.

    /usr/bin/python3 Testing/Benchmarks/benchmark_exact_fill.py --data build/Data/meshes
"""

import argparse
import os
import platform
import statistics
import sys
import tempfile
import time

from benchmark_voxelize import load  # the script's folder is on sys.path

import slicemap
from slicemap.pipeline import update
from slicemap.vtkIOSlicemapOpenVDB import vtkSlicemapOpenVDBWriter

RULES = ("parity", "nonzero")
GOAL = 1.5


def run(mesh, n, rule, path):
    """One exact solid run into .vdb: (query seconds, whole seconds, active voxels)."""
    voxelizer = slicemap.vtkSlicemapExactVoxelizer()
    voxelizer.SetInputData(mesh)
    voxelizer.SetDimensions(n, n, n)
    voxelizer.SetModeToSolid()
    if rule == "parity":
        voxelizer.SetFillRuleToParity()
    else:
        voxelizer.SetFillRuleToNonZero()
    writer = vtkSlicemapOpenVDBWriter()
    writer.SetInputConnection(voxelizer.GetOutputPort())
    writer.SetFileName(path)
    t0 = time.perf_counter()
    update(writer, run=writer.Write)
    seconds = time.perf_counter() - t0
    stages = {
        voxelizer.GetStageName(i): voxelizer.GetStageSeconds(i)
        for i in range(voxelizer.GetNumberOfStages())
    }
    return stages.get("query", float("nan")), seconds, writer.GetNumberOfActiveVoxels()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="build/Data/meshes")
    parser.add_argument("--sizes", type=int, nargs="+", default=[128, 256, 512, 1024, 2048, 4096])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--subdivisions", type=int, default=2)
    parser.add_argument("--temp", default=None, help="folder for the .vdb files")
    args = parser.parse_args()

    mesh = load(os.path.join(args.data, "bunny00.off"), args.subdivisions)
    load_before = os.getloadavg()[0]
    print(f"# Exact backend: nonzero against parity, {time.strftime('%Y-%m-%d')}")
    print(f"machine: {platform.node()}, {os.cpu_count()} cores; load average {load_before:.2f}")
    print(
        f"bunny00 Loop-subdivided {args.subdivisions}x ({mesh.GetNumberOfPolys()} triangles), "
        f"solid, median of {args.repeat} runs (the rules alternating), into .vdb tile by tile"
    )
    print()
    print(
        "| size | parity query s | nonzero query s | nonzero / parity | goal "
        "| parity run s | nonzero run s | active voxels |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory(dir=args.temp) as folder:
        path = os.path.join(folder, "out.vdb")
        for n in args.sizes:
            query = {rule: [] for rule in RULES}
            whole = {rule: [] for rule in RULES}
            active = {}
            for _ in range(args.repeat):
                for rule in RULES:
                    q, s, voxels = run(mesh, n, rule, path)
                    query[rule].append(q)
                    whole[rule].append(s)
                    active[rule] = voxels
            qp, qn = (statistics.median(query[rule]) for rule in RULES)
            sp, sn = (statistics.median(whole[rule]) for rule in RULES)
            voxels = f"{active['nonzero']:,}"
            if active["parity"] != active["nonzero"]:
                voxels += f" (parity {active['parity']:,})"
            print(
                f"| {n}³ | {qp:.3f} | {qn:.3f} | {qn / qp:.2f}x | {GOAL}x "
                f"| {sp:.2f} | {sn:.2f} | {voxels} |",
                flush=True,
            )
    print()
    print(f"load average {load_before:.2f} at the start, {os.getloadavg()[0]:.2f} at the end")
    return 0


if __name__ == "__main__":
    sys.exit(main())
