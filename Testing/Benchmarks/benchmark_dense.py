#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Dense output end to end: bunny00 solid at 1024^3 on the GPU path, input
polydata to finished vtkImageData (the filter's "voxelize" stage: GL context
creation excluded, reported apart), in fresh processes.

Prints a Markdown table, one row a build (--build, repeatable: another build
folder measured in the same run is the peer), median over --processes fresh
processes, builds alternating:
- first: the first update of a process (a fresh 1 GiB Occupancy array);
- again: a second update after Modified(), no one holding the first output
  (the array is refilled in place);
- held: an update while the caller holds the previous output's array (a
  fresh array again);
and the median GPU stages of the first update.

    xvfb-run -a /usr/bin/python3 Testing/Benchmarks/benchmark_dense.py --data build/Data/meshes
"""

import argparse
import glob
import json
import os
import platform
import statistics
import subprocess
import sys

STAGES = ("context", "render", "readback", "unpack")


def worker(args):
    import slicemap
    from slicemap.scenes import read_mesh

    mesh = read_mesh(os.path.join(args.data, args.mesh + ".off"))
    voxelizer = slicemap.vtkSlicemapVoxelizer()
    voxelizer.SetInputData(mesh)
    voxelizer.SetDimensions(args.n, args.n, args.n)
    voxelizer.SetMode(voxelizer.SOLID)
    voxelizer.SetFillRuleToParity()

    def update():
        voxelizer.Modified()
        voxelizer.Update()
        return {
            voxelizer.GetStageName(i): voxelizer.GetStageSeconds(i)
            for i in range(voxelizer.GetNumberOfStages())
        }

    first = update()
    again = update()
    held = voxelizer.GetOutput().GetPointData().GetScalars()
    held_stages = update()
    assert voxelizer.GetOutput().GetPointData().GetScalars() is not held
    print(
        json.dumps(
            {
                "first": first,
                "again": again,
                "held": held_stages,
                "triangles": mesh.GetNumberOfCells(),
            }
        )
    )


def worker_result(script, *args, env=None):
    """Run `script` (a benchmark's __file__) again with `args` in a fresh
    process, which must succeed; return the JSON of its last line of output."""
    out = subprocess.run(
        [sys.executable, script, *args], env=env, check=True, capture_output=True, text=True
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def python_path(build):
    found = glob.glob(os.path.join(build, "lib", "python3*", "dist-packages"))
    if not found:
        sys.exit(f"benchmark_dense: no lib/python3*/dist-packages under {build}")
    return found[0]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", default="build/Data/meshes")
    parser.add_argument("--mesh", default="bunny00")
    parser.add_argument("--n", type=int, default=1024)
    parser.add_argument("--processes", type=int, default=5)
    parser.add_argument("--build", action="append", help="build folder (default build)")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        return worker(args)
    builds = args.build or ["build"]
    runs = {build: [] for build in builds}
    for _ in range(args.processes):
        for build in builds:
            env = dict(os.environ, PYTHONPATH=python_path(build))
            worker_args = ["--worker", "--data", args.data, "--mesh", args.mesh, "--n", str(args.n)]
            runs[build].append(worker_result(__file__, *worker_args, env=env))
    load = os.getloadavg()[0]
    triangles = runs[builds[0]][0]["triangles"]
    print(
        f"{args.mesh} ({triangles} triangles) solid {args.n}^3, GPU path, "
        f"{platform.node()}, load {load:.1f}, median of {args.processes} processes\n"
    )
    print("| build | first s | again s | held s | first: " + " / ".join(STAGES) + " |")
    print("|---|---|---|---|---|")
    for build in builds:

        def median(key, stage="voxelize", build=build):
            return statistics.median(r[key][stage] for r in runs[build])

        stages = " / ".join(f"{median('first', s):.3f}" for s in STAGES)
        print(
            f"| {build} | {median('first'):.3f} | {median('again'):.3f} | "
            f"{median('held'):.3f} | {stages} |"
        )


if __name__ == "__main__":
    main()
