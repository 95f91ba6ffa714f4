#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""The winding fill rule on open meshes: seconds against nonzero and libigl's
fast winding number, and the voxels wrong against the undamaged solid.

Meshes: CGAL's bunny00 (75k triangles) and the bunny of benchmark_fill.py
(bunny00 after two Loop subdivisions, 1.2M triangles), each with 1% of its
triangles removed at random (seed 24). For each grid size: the median seconds
of --repeat runs of the exact backend's winding and nonzero solids of the
damaged mesh (the rules alternating; the "voxelize" stage; with --gpu also the
GPU backend's), of libigl's igl.fast_winding_number at the same voxel centres
(in slabs of at most 2^24 centres, its tree built for each), and the voxels
wrong against the truth (the exact nonzero solid of the undamaged mesh on the
same grid) of winding, nonzero, parity and libigl (|w| > 1/2). The winding
run's stages (of the last run): "winding" is the caps and their sampling,
"query" the exact scan.

Run it with libigl importable (e.g. the venv scripts/igl-venv.sh makes):

    build/igl-venv/bin/python Testing/Benchmarks/benchmark_winding.py \
        --data build/Data/meshes
"""

import argparse
import os
import platform
import statistics
import subprocess
import sys
import time

import numpy as np
import vtk
from benchmark_fill import bunny  # the script's folder is on sys.path

import slicemap
from slicemap.scenes import read_mesh

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import slicemap_meshes as meshes  # noqa: E402

SLAB = 1 << 24  # libigl's queries per call: bounds the memory of its output


def igl_winding(igl, V, F, points):
    """libigl's fast winding number at `points`, slab by slab, and its seconds."""
    start = time.perf_counter()
    w = np.concatenate(
        [igl.fast_winding_number(V, F, points[s : s + SLAB]) for s in range(0, len(points), SLAB)]
    )
    return w, time.perf_counter() - start


def timed(voxelizer, V, F, fill, n, bounds):
    occupancy, filt = meshes.voxelize(V, F, None, fill, (n, n, n), bounds, voxelizer=voxelizer)
    stages = {
        filt.GetStageName(i): filt.GetStageSeconds(i) for i in range(filt.GetNumberOfStages())
    }
    return occupancy.copy(), stages


def measure(args, igl, name, mesh, n):
    """One row of the table: `mesh` (undamaged) at n^3."""
    V, F = meshes.arrays(mesh)
    damaged = meshes.removed(F, 0.01, np.random.default_rng(24))
    bounds = mesh.GetBounds()
    exact = slicemap.vtkSlicemapExactVoxelizer()
    truth, _ = timed(exact, V, F, "nonzero", n, bounds)
    seconds = {"winding": [], "nonzero": [], "gpu winding": [], "gpu nonzero": [], "libigl": []}
    gpu = slicemap.vtkSlicemapVoxelizer() if args.gpu else None
    solids, stages = {}, {}
    for _ in range(args.repeat):
        for fill in ("winding", "nonzero"):
            solids[fill], stages[fill] = timed(exact, V, damaged, fill, n, bounds)
            seconds[fill].append(stages[fill]["voxelize"])
            if gpu:
                _, gpu_stages = timed(gpu, V, damaged, fill, n, bounds)
                seconds["gpu " + fill].append(gpu_stages["voxelize"])
    solids["parity"], _ = timed(exact, V, damaged, "parity", n, bounds)
    points = meshes.centres(exact.GetOutput())
    for _ in range(args.igl_repeat):
        w, spent = igl_winding(igl, V, damaged, points)
        seconds["libigl"].append(spent)
    solids["libigl"] = np.abs(w) > 0.5
    median = {key: statistics.median(value) if value else None for key, value in seconds.items()}
    wrong = {key: int(np.count_nonzero(solid != truth)) for key, solid in solids.items()}
    return {
        "name": name,
        "triangles": len(damaged),
        "n": n,
        "seconds": median,
        "wrong": wrong,
        "volume": int(truth.sum()),
        "stages": stages["winding"],
    }


def row(r, gpu):
    s, wrong, volume = r["seconds"], r["wrong"], r["volume"]
    ratio = s["winding"] / s["nonzero"]
    goal = (
        ""
        if r["n"] != 256 or r["triangles"] < 10**6
        else (" (goal 2x)" if ratio <= 2 else " (goal 2x: missed)")
    )
    speedup = s["libigl"] / s["winding"]
    margin = wrong["libigl"] + 1e-4 * volume
    verdict = "ok" if wrong["winding"] <= margin else "missed"
    stages = " / ".join(f"{r['stages'].get(k, 0.0):.3f}" for k in ("check", "winding", "query"))
    gpu_cells = f" {s['gpu winding']:.3f} | {s['gpu nonzero']:.3f} |" if gpu else ""
    fast = "" if speedup >= 20 else " (goal 20x: missed)"
    w = wrong
    return (
        f"| {r['name']} | {r['triangles']} | {r['n']}^3 | {s['winding']:.3f} | "
        f"{s['nonzero']:.3f} | {ratio:.2f}x{goal} |{gpu_cells} {s['libigl']:.2f} | "
        f"{speedup:.0f}x{fast} | {stages} | {w['winding']} | {w['nonzero']} | {w['parity']} | "
        f"{w['libigl']} | {volume} | {verdict} |"
    )


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="build/Data/meshes", help="folder of CGAL's meshes")
    parser.add_argument("--sizes", type=int, nargs="+", default=[128, 256, 512])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--igl-repeat", type=int, default=3, help="runs of libigl (slow)")
    parser.add_argument("--gpu", action="store_true", help="also time the GPU backend")
    parser.add_argument(
        "--meshes", nargs="+", default=["small", "large"], help="small: bunny00, large: x16"
    )
    args = parser.parse_args()
    import igl

    vtk.vtkObject.GlobalWarningDisplayOff()  # the damaged meshes' open-edge warnings
    scenes = []
    if "small" in args.meshes:
        scenes.append(("bunny00", read_mesh(os.path.join(args.data, "bunny00.off"))))
    if "large" in args.meshes:
        scenes.append(("bunny00 x16 (Loop 2)", bunny(args.data)))
    uptime = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    print(f"# Winding fill rule on open meshes, {time.strftime('%Y-%m-%d %H:%M %Z')}")
    print(f"machine: {platform.node()}, {os.cpu_count()} cores; load: {uptime}")
    print(
        f"exact backend, medians of {args.repeat} runs (winding and nonzero alternating), "
        f"libigl of {args.igl_repeat}; 1% of the triangles removed; wrong: voxels differing "
        "from the undamaged mesh's solid; ok: winding wrong <= libigl's + 0.01% of the solid\n"
    )
    gpu_head = " gpu winding s | gpu nonzero s |" if args.gpu else ""
    print(
        "| mesh | triangles | grid | winding s | nonzero s | winding / nonzero |"
        f"{gpu_head} libigl fast wn s | libigl / winding | winding stages check / winding / "
        "query | wrong winding | wrong nonzero | wrong parity | wrong libigl | solid voxels | "
        "goal |"
    )
    print(
        "|---|---:|---:|---:|---:|---:|"
        + ("---:|---:|" if args.gpu else "")
        + "---:|---:|---|---:|---:|---:|---:|---:|---|"
    )
    for name, mesh in scenes:
        for n in args.sizes:
            print(row(measure(args, igl, name, mesh, n), args.gpu))
            sys.stdout.flush()
    uptime = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    print(f"\nload at the end: {uptime}")


if __name__ == "__main__":
    main()
