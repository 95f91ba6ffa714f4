#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""The cost of label volumes: N overlapping parts by block against one solid of
their union, and against voxelizing each part alone on the grid and merging.

Scenes: N spheres (seed 25) of random centres and radii in a unit box, their
resolution chosen so the scene has about --triangles triangles in all. For each
N and grid size, the median seconds (the "voxelize" stage) of --repeat runs of
- union: the appended scene, no labels (one backend run);
- labels: the multiblock with LabelSource Blocks, overlap last (one backend run
  a part, each over the voxels its bounds reach, then the policy);
- each + merge: every part alone on the whole grid (a run each) and numpy's
  "later wins" merge (only up to --merge-max parts: it grows as N x the grid),
with the contested voxels. The issue's goals: labels at most 1.5x union, and
10x faster than each + merge.

With --vdb, the label volume into a .vdb label grid instead, each way in a
process of its own (wall seconds of update and write, peak resident memory):
from the dense Labels (StreamFromVoxelizer off) against from slabs of labels.

    PYTHONPATH=build/lib/python3.11/dist-packages python3 \\
        Testing/Benchmarks/benchmark_labels.py --parts 10 100 --sizes 128
"""

import argparse
import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
import vtk
from vtkmodules.util.numpy_support import vtk_to_numpy

import slicemap

Base = slicemap.vtkSlicemapVoxelizerBase


def scene(parts, triangles):
    """N spheres of about triangles / N triangles each, and the multiblock of them."""
    rng = np.random.default_rng(25)
    resolution = max(6, int(round((triangles / (2.0 * parts)) ** 0.5)))
    blocks = vtk.vtkMultiBlockDataSet()
    for i in range(parts):
        source = vtk.vtkSphereSource()
        source.SetCenter(*rng.uniform(0.15, 0.85, 3))
        source.SetRadius(rng.uniform(0.04, 0.15) * (10.0 / parts) ** (1 / 3))
        source.SetThetaResolution(resolution)
        source.SetPhiResolution(resolution)
        source.Update()
        blocks.SetBlock(i, source.GetOutput())
    return blocks


def voxelizer(backend, data, n, labels=False):
    kind = slicemap.vtkSlicemapVoxelizer if backend == "gpu" else slicemap.vtkSlicemapExactVoxelizer
    v = kind()
    v.SetInputData(data)
    v.SetDimensions(n, n, n)
    v.SetModelBounds(-0.05, 1.05, -0.05, 1.05, -0.05, 1.05)
    v.SetModeToSolid()
    if labels:
        v.SetLabelSourceToBlocks()
    return v


def timed(v):
    v.Modified()
    v.Update()
    return v.GetStageSeconds("voxelize")


def each_and_merge(backend, blocks, n):
    start = time.perf_counter()
    merged = np.zeros(n**3, np.uint16)
    for i in range(blocks.GetNumberOfBlocks()):
        v = voxelizer(backend, blocks.GetBlock(i), n)
        v.Update()
        merged[vtk_to_numpy(v.GetOutput().GetPointData().GetArray("Occupancy")) > 0] = i + 1
    return time.perf_counter() - start, merged


def measure(args, parts, n):
    blocks = scene(parts, args.triangles)
    append = vtk.vtkAppendPolyData()
    for i in range(parts):
        append.AddInputData(blocks.GetBlock(i))
    append.Update()
    union = voxelizer(args.backend, append.GetOutput(), n)
    labels = voxelizer(args.backend, blocks, n, labels=True)
    seconds = {"union": [], "labels": [], "merge": []}
    for _ in range(args.repeat):
        seconds["union"].append(timed(union))
        seconds["labels"].append(timed(labels))
    merged = None
    if parts <= args.merge_max:
        spent, merged = each_and_merge(args.backend, blocks, n)
        seconds["merge"].append(spent)
    result = vtk_to_numpy(labels.GetOutput().GetPointData().GetArray("Labels"))
    same = "" if merged is None else ("yes" if np.array_equal(result, merged) else "NO")
    return {
        "parts": parts,
        "triangles": union.GetNumberOfTriangles(),
        "n": n,
        "seconds": {k: statistics.median(v) if v else None for k, v in seconds.items()},
        "contested": labels.GetNumberOfContestedVoxels(),
        "same": same,
    }


def row(r):
    s = r["seconds"]
    ratio = s["labels"] / s["union"]
    merge = f"{s['merge']:.2f} | {s['merge'] / s['labels']:.1f}x" if s["merge"] else "- | -"
    return (
        f"| {r['parts']} | {r['triangles']} | {r['n']}^3 | {s['union']:.3f} | {s['labels']:.3f} | "
        f"{ratio:.2f}x | {merge} | {r['same'] or '-'} | {r['contested']} |"
    )


def write_vdb(args, parts, n, way):
    """One .vdb label grid written `way` ("dense" or "slabs"): its seconds,
    peak MiB, labelled voxels and file MiB."""
    blocks = scene(parts, args.triangles)
    labels = voxelizer(args.backend, blocks, n, labels=True)
    with tempfile.TemporaryDirectory() as folder:
        writer = slicemap.vtkSlicemapOpenVDBWriter()
        writer.SetInputConnection(labels.GetOutputPort())
        writer.SetFileName(os.path.join(folder, "labels.vdb"))
        writer.SetGridTypeToLabels()
        writer.SetStreamFromVoxelizer(way == "slabs")
        start = time.perf_counter()
        if not writer.Write():
            raise SystemExit(f"{way}: the write failed")
        seconds = time.perf_counter() - start
        size = os.path.getsize(writer.GetFileName()) / 2**20
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return {
        "seconds": seconds,
        "peak": peak,
        "voxels": writer.GetNumberOfActiveVoxels(),
        "mib": size,
    }


def vdb_row(args, parts, n):
    """Both ways, each in a fresh process (so that peaks are their own)."""
    runs = {}
    for way in ("dense", "slabs"):
        command = [sys.executable, __file__, "--one", way, "--parts", str(parts), "--sizes", str(n)]
        command += ["--triangles", str(args.triangles), "--backend", args.backend]
        done = subprocess.run(command, capture_output=True, text=True)
        lines = done.stdout.strip().splitlines()
        runs[way] = json.loads(lines[-1]) if done.returncode == 0 and lines else None
    cells = [f"{parts}", f"{n}^3"]
    for way in ("dense", "slabs"):
        r = runs[way]
        cells += [f"{r['seconds']:.2f}", f"{r['peak']:.0f}"] if r else ["refused", "-"]
    r = runs["slabs"] or runs["dense"]
    cells += [f"{r['voxels']}", f"{r['mib']:.1f}"] if r else ["-", "-"]
    return "| " + " | ".join(cells) + " |"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--parts", type=int, nargs="+", default=[10, 100, 1000])
    parser.add_argument("--triangles", type=int, default=1_000_000)
    parser.add_argument("--sizes", type=int, nargs="+", default=[256])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--merge-max", type=int, default=100, help="most parts to run one by one")
    parser.add_argument("--backend", choices=("exact", "gpu"), default="exact")
    parser.add_argument("--vdb", action="store_true", help="into .vdb: dense against slabs")
    parser.add_argument("--one", choices=("dense", "slabs"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        print(json.dumps(write_vdb(args, args.parts[0], args.sizes[0], args.one)))
        return
    uptime = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    print(f"# Label volumes, {time.strftime('%Y-%m-%d %H:%M %Z')}")
    print(f"machine: {platform.node()}, {os.cpu_count()} cores; load: {uptime}")
    if args.vdb:
        print(f"{args.backend} backend, solid, into a .vdb label grid, one run each way\n")
        print(
            "| parts | grid | from dense s | dense peak MiB | from slabs s | slabs peak MiB | "
            "labelled voxels | file MiB |"
        )
        print("|---:|---:|---:|---:|---:|---:|---:|---:|")
        for parts in args.parts:
            for n in args.sizes:
                print(vdb_row(args, parts, n), flush=True)
        return
    print(
        f"{args.backend} backend, solid, medians of {args.repeat} runs (voxelize stage); "
        "each + merge: one run, wall clock; same: labels equal the merge\n"
    )
    print(
        "| parts | triangles | grid | union s | labels s | labels / union | each + merge s | "
        "merge / labels | same | contested voxels |"
    )
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|")
    for parts in args.parts:
        for n in args.sizes:
            print(row(measure(args, parts, n)), flush=True)
    uptime = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    print(f"\nload at the end: {uptime}")


if __name__ == "__main__":
    main()
