#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""A folder of small meshes: one batch run (`slicemap voxelize *.stl
--output-dir`, one process and one GL context) against one `slicemap
voxelize` process a mesh, as a shell loop runs them.

The meshes are --count closed spheres, ellipsoids and tori of about 1000 to
3000 triangles (fixed seed), as binary STL. Both ways write the same .vti
volumes (--dims a side). Seconds are wall-clock time of the whole command(s),
start-up included: the median of --repeats batch runs, and of --repeats
passes of the separate runs; the start-up row is the median of 10
`python3 -c "import slicemap.cli, slicemap.scenes"` (the modules a run loads
before it reads anything).

    PYTHONPATH=build/lib/python3.11/dist-packages xvfb-run -a /usr/bin/python3 \\
        Testing/Benchmarks/benchmark_batch.py --table docs/benchmark-batch.md
"""

import argparse
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

import numpy


def write_meshes(folder, count, seed=7):
    """`count` small closed meshes (sphere, ellipsoid, torus in turn) as STL."""
    from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
    from vtkmodules.vtkCommonTransforms import vtkTransform
    from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkTriangleFilter
    from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
    from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource, vtkSphereSource
    from vtkmodules.vtkIOGeometry import vtkSTLWriter

    rng = numpy.random.default_rng(seed)
    paths = []
    for index in range(count):
        if index % 3 == 2:
            shape = vtkParametricTorus()
            shape.SetRingRadius(1.0)
            shape.SetCrossSectionRadius(rng.uniform(0.2, 0.5))
            source = vtkParametricFunctionSource()
            source.SetParametricFunction(shape)
            source.SetUResolution(int(rng.integers(30, 50)))
            source.SetVResolution(int(rng.integers(15, 25)))
            weld = vtkCleanPolyData()  # the seams shared: a closed surface
            weld.SetInputConnection(source.GetOutputPort())
            weld.ConvertPolysToLinesOff()
            last = weld
        else:
            source = vtkSphereSource()
            source.SetThetaResolution(int(rng.integers(30, 50)))
            source.SetPhiResolution(int(rng.integers(20, 35)))
            last = source
        transform = vtkTransform()
        transform.RotateWXYZ(rng.uniform(0, 180), *rng.normal(size=3))
        transform.Scale(*(rng.uniform(0.5, 2.0, 3) if index % 3 == 1 else [1.0] * 3))
        moved = vtkTransformPolyDataFilter()
        moved.SetTransform(transform)
        moved.SetInputConnection(last.GetOutputPort())
        triangles = vtkTriangleFilter()
        triangles.SetInputConnection(moved.GetOutputPort())
        writer = vtkSTLWriter()
        paths.append(os.path.join(folder, f"mesh{index:03d}.stl"))
        writer.SetFileName(paths[-1])
        writer.SetInputConnection(triangles.GetOutputPort())
        writer.SetFileTypeToBinary()
        writer.Write()
    return paths


def timed(command):
    t0 = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--count", type=int, default=100)
    parser.add_argument("--dims", type=int, default=64)
    parser.add_argument("--backend", default="gpu", choices=["gpu", "exact"])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--table", default=None, help="write the Markdown table here too")
    args = parser.parse_args()
    slicemap = [sys.executable, "-m", "slicemap", "voxelize"]
    common = ["--dims", *[str(args.dims)] * 3, "--backend", args.backend, "--quiet"]
    load = os.getloadavg()[0]  # the machine is shared: say how busy it was
    with tempfile.TemporaryDirectory() as folder:
        meshes = write_meshes(folder, args.count)
        out = os.path.join(folder, "out")
        os.mkdir(out)
        startup = statistics.median(
            timed([sys.executable, "-c", "import slicemap.cli, slicemap.scenes"]) for _ in range(10)
        )
        batch, separate = [], []
        for _ in range(args.repeats):
            batch.append(timed(slicemap + meshes + ["--output-dir", out] + common))
            separate.append(
                sum(
                    timed(slicemap + [mesh, "-o", os.path.join(out, f"{i}.vti")] + common)
                    for i, mesh in enumerate(meshes)
                )
            )
    batch_s, separate_s = statistics.median(batch), statistics.median(separate)
    lines = [
        f"# Batch runs against separate runs, {time.strftime('%Y-%m-%d')}",
        "",
        f"Machine: {os.cpu_count()} cores ({platform.machine()}), shared with other jobs "
        f"(noisy); backend {args.backend}; {args.count} meshes of about 1000-3000 triangles "
        f"(binary STL) to {args.dims}^3 .vti; median of {args.repeats} repeats; load average "
        f"{load:.1f} at the start, {os.getloadavg()[0]:.1f} at the end.",
        "",
        "| way | total seconds | seconds a mesh | separate / this |",
        "|---|---:|---:|---:|",
        f"| {args.count} separate `slicemap voxelize IN -o OUT` runs | {separate_s:.2f} | "
        f"{separate_s / args.count:.3f} | 1.0x |",
        f"| one `slicemap voxelize IN... --output-dir DIR` run | {batch_s:.2f} | "
        f"{batch_s / args.count:.3f} | {separate_s / batch_s:.1f}x |",
        f'| start-up alone: `python3 -c "import slicemap.cli, slicemap.scenes"` | '
        f"{startup:.3f} | | |",
    ]
    print("\n".join(lines))
    if args.table:
        with open(args.table, "w") as stream:
            stream.write("<!-- generated by Testing/Benchmarks/benchmark_batch.py -->\n")
            stream.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
