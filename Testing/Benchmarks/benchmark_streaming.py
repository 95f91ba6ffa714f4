#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Streaming: a volume voxelized whole against the same volume in pieces.

bunny00 at N^3 (default 512) on each backend and mode, updated once whole
and then as P pieces (default 8, UpdatePiece p of P, split by VTK's
vtkExtentTranslator as writers and ParaView split it), each piece's output
dropped before the next as a streaming writer would. Every configuration
runs in a fresh process: seconds are the median of --repeats runs of the
whole job (the sum of its updates; context creation excluded by warming the
filter on a tiny grid first), peak memory is the process's maximum resident
set (ru_maxrss) minus its resident set before the update, median too. The
last column checks that the pieces' set voxels (each counted once) add up to
the whole's.

    xvfb-run -a /usr/bin/python3 Testing/Benchmarks/benchmark_streaming.py \\
        --data build/Data/meshes --table docs/benchmark-streaming.md
"""

import argparse
import json
import os
import platform
import resource
import statistics
import time

from benchmark_dense import worker_result  # the script's folder is on sys.path


def resident_mib():
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def owned_voxels(image, size):
    """Set voxels of a piece that no later piece repeats: VTK's point extents
    share their upper boundary layer with the next piece's, so it is left out
    (but for the grid's last layer)."""
    from vtk.util.numpy_support import vtk_to_numpy

    x0, x1, y0, y1, z0, z1 = image.GetExtent()
    voxels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(
        z1 - z0 + 1, y1 - y0 + 1, x1 - x0 + 1
    )
    keep = [slice(None, None if hi == size - 1 else -1) for hi in (z1, y1, x1)]
    return int(voxels[tuple(keep)].sum(dtype="int64"))


def run_one(mesh_path, backend, mode, size, pieces):
    """One configuration in this process: a JSON line of seconds and memory."""
    import slicemap
    from slicemap.scenes import read_mesh

    mesh = read_mesh(mesh_path)
    filt = (
        slicemap.vtkSlicemapVoxelizer()
        if backend == "gpu"
        else slicemap.vtkSlicemapExactVoxelizer()
    )
    filt.SetInputData(mesh)
    filt.SetMode({"surface": 0, "solid": 1, "conservative": 2}[mode])
    filt.SetFillRuleToParity()
    filt.SetDimensions(8, 8, 8)
    filt.Update()  # the GL context and the shaders, outside the timing
    filt.SetDimensions(size, size, size)
    before = resident_mib()
    occupied, piece_seconds = 0, []
    for piece in range(pieces):
        p0 = time.perf_counter()
        if pieces == 1:
            filt.UpdateWholeExtent()
        else:
            filt.UpdatePiece(piece, pieces, 0)
        piece_seconds.append(time.perf_counter() - p0)
        occupied += owned_voxels(filt.GetOutput(), size)
    seconds = sum(piece_seconds)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    print(
        json.dumps(
            {
                "seconds": seconds,
                "peak_mib": peak - before,
                "occupied": occupied,
                "piece_seconds": piece_seconds,
            }
        )
    )


def measure(args, backend, mode, pieces):
    runs = []
    for _ in range(args.repeats):
        one = ["--one", backend, mode, str(pieces), "--data", args.data, "--size", str(args.size)]
        runs.append(worker_result(__file__, *one))
    return {
        "seconds": statistics.median(r["seconds"] for r in runs),
        "peak_mib": statistics.median(r["peak_mib"] for r in runs),
        "occupied": runs[0]["occupied"],
        "piece": statistics.median(s for r in runs for s in r["piece_seconds"]),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", required=True, help="folder of CGAL's .off meshes")
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--pieces", type=int, default=8)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--backends", nargs="+", default=["gpu", "exact"])
    parser.add_argument("--modes", nargs="+", default=["surface", "solid"])
    parser.add_argument("--table", default=None, help="write the Markdown table here too")
    parser.add_argument(
        "--one", nargs=3, metavar=("BACKEND", "MODE", "PIECES"), help=argparse.SUPPRESS
    )
    args = parser.parse_args()
    mesh = os.path.join(args.data, "bunny00.off")
    if args.one:
        run_one(mesh, args.one[0], args.one[1], args.size, int(args.one[2]))
        return

    n, p = args.size, args.pieces
    lines = [
        "# Benchmark: streaming (pieces against whole)",
        "",
        "Made by `Testing/Benchmarks/benchmark_streaming.py`.",
        "",
        f"bunny00 at {n}^3, whole against {p} pieces (UpdatePiece, vtkExtentTranslator "
        f"BLOCK_MODE); median of {args.repeats} fresh processes; peak = max resident set "
        "minus resident set before the update.",
        f"Machine: {platform.node()}, {os.cpu_count()} CPUs (shared, noisy), Mesa llvmpipe.",
        "",
        f"| backend | mode | whole s | {p} pieces s | ratio | one piece s (median) | "
        f"whole peak MiB | {p} pieces peak MiB | memory ratio | voxels equal |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for backend in args.backends:
        for mode in args.modes:
            whole = measure(args, backend, mode, 1)
            split = measure(args, backend, mode, p)
            lines.append(
                f"| {backend} | {mode} | {whole['seconds']:.2f} | {split['seconds']:.2f} | "
                f"{split['seconds'] / whole['seconds']:.2f} | {split['piece']:.3f} | "
                f"{whole['peak_mib']:.0f} | {split['peak_mib']:.0f} | "
                f"{split['peak_mib'] / max(whole['peak_mib'], 1e-9):.2f} | "
                f"{'yes' if whole['occupied'] == split['occupied'] else 'NO'} |"
            )
            print(lines[-1], flush=True)
    text = "\n".join(lines) + "\n"
    print(text)
    if args.table:
        with open(args.table, "w") as table:
            table.write(text)


if __name__ == "__main__":
    main()
