#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Volume fractions: a solid update with GenerateVolumeFraction against the
conservative update of the same mesh on the same grid, exact backend, same run.

Prints two Markdown tables. Speed: median seconds of the "voxelize" stage
(input polydata to finished vtkImageData) over --repeat runs (conservative,
solid and solid with fractions alternating), the "fraction" stage alone, and
the fraction run's ratio to the conservative run (goal: at most 2x), for the
bunny of benchmark_fill.py (CGAL's bunny00 after two Loop subdivisions, 1.2M
triangles) and bunny00 itself at --sizes. Convergence: the volume from the
fractions (GetFractionVolume, double) and from the voxel count
(GetSolidVolume) against vtkMassProperties, as the grid grows (bunny00,
armadillo, elephant at 64^3 .. --largest^3).

    /usr/bin/python3 Testing/Benchmarks/benchmark_fraction.py --data build/Data/meshes
"""

import argparse
import os
import platform
import statistics
import sys
import time

from benchmark_fill import bunny  # the script's folder is on sys.path
from vtkmodules.vtkFiltersCore import vtkMassProperties

import slicemap
from slicemap.scenes import read_mesh

GOAL = 2.0


def run(voxelizer, mesh, n, mode, fraction):
    """The stages of one update (`mode` a voxelizer mode)."""
    voxelizer.SetInputData(mesh)
    voxelizer.SetDimensions(n, n, n)
    voxelizer.SetMode(mode)
    voxelizer.SetGenerateVolumeFraction(fraction)
    voxelizer.Modified()
    voxelizer.Update()
    return {
        voxelizer.GetStageName(i): voxelizer.GetStageSeconds(i)
        for i in range(voxelizer.GetNumberOfStages())
    }


def speed(voxelizer, name, mesh, n, repeat):
    """One row of the speed table."""
    runs = {
        "conservative": (voxelizer.CONSERVATIVE, False),
        "solid": (voxelizer.SOLID, False),
        "fraction": (voxelizer.SOLID, True),
    }
    times = {key: [] for key in runs}
    fraction_stage = []
    for _ in range(repeat):
        for key, (mode, fraction) in runs.items():  # alternating: load changes hit all
            stages = run(voxelizer, mesh, n, mode, fraction)
            times[key].append(stages["voxelize"])
            if fraction:
                fraction_stage.append(stages["fraction"])
    median = {key: statistics.median(values) for key, values in times.items()}
    ratio = median["fraction"] / median["conservative"]
    verdict = "met" if ratio <= GOAL else "missed"
    print(
        f"| {name} | {mesh.GetNumberOfPolys():,} | {n}^3 | {median['conservative']:.3f} | "
        f"{median['solid']:.3f} | {median['fraction']:.3f} | "
        f"{statistics.median(fraction_stage):.3f} | {ratio:.2f}x ({verdict}) |"
    )
    sys.stdout.flush()


def convergence(voxelizer, name, mesh, sizes):
    """The rows of the convergence table for one mesh."""
    mass = vtkMassProperties()
    mass.SetInputData(mesh)
    mass.Update()
    reference = mass.GetVolume()
    for n in sizes:
        run(voxelizer, mesh, n, voxelizer.SOLID, True)
        fraction = voxelizer.GetFractionVolume() / reference - 1.0
        count = voxelizer.GetSolidVolume() / reference - 1.0
        print(f"| {name} | {n}^3 | {fraction:+.1e} | {count:+.1e} |")
        sys.stdout.flush()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="build/Data/meshes", help="folder of CGAL's meshes")
    parser.add_argument("--sizes", type=int, nargs="+", default=[256])
    parser.add_argument("--largest", type=int, default=512)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()

    voxelizer = slicemap.vtkSlicemapExactVoxelizer()
    meshes = {"bunny00 x16 (Loop 2)": bunny(args.data)}
    for name in ("bunny00", "armadillo", "elephant"):
        meshes[name] = read_mesh(os.path.join(args.data, name + ".off"))
    print(f"# Volume fractions, {time.strftime('%Y-%m-%d %H:%M')}")
    print(
        f"machine: {platform.node()}, {os.cpu_count()} cores, load {os.getloadavg()[0]:.2f} "
        f"at the start; exact backend; median of {args.repeat} runs, seconds of the "
        "'voxelize' stage\n"
    )
    print("| mesh | triangles | grid | conservative s | solid s | solid + fractions s | "
          "fraction stage s | fractions / conservative (goal 2x) |")  # fmt: skip
    print("|---|---:|---|---:|---:|---:|---:|---:|")
    for name in ("bunny00 x16 (Loop 2)", "bunny00"):
        for n in args.sizes:
            speed(voxelizer, name, meshes[name], n, args.repeat)
    print(f"\nload {os.getloadavg()[0]:.2f} after the speed table\n")
    print("| mesh | grid | volume from fractions / vtkMassProperties - 1 | "
          "from voxel counts / vtkMassProperties - 1 |")  # fmt: skip
    print("|---|---|---:|---:|")
    sizes = [n for n in (64, 128, 256, 512, 1024) if n <= args.largest]
    for name in ("bunny00", "armadillo", "elephant"):
        convergence(voxelizer, name, meshes[name], sizes)


if __name__ == "__main__":
    main()
