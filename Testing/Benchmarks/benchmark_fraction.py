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
armadillo, elephant at 64^3 .. --largest^3). Labels: the fraction run of
a label volume (blocks: GenerateVolumeFraction with LabelSource blocks)
against the same blocks without labels, for one part (the 1.2M-triangle
bunny), bunny00 with a small sphere on its tip, four bunny00 in a row whose
tips touch and eight overlapping bunny00 (--labels-only: that table alone).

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


def label_inputs(big, small):
    """The label table's inputs: name -> list of closed parts."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonTransforms import vtkTransform
    from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
    from vtkmodules.vtkFiltersSources import vtkSphereSource

    b = small.GetBounds()
    size = b[1] - b[0]

    def moved(dx, dy, dz):
        transform = vtkTransform()
        transform.Translate(dx, dy, dz)
        move = vtkTransformPolyDataFilter()
        move.SetTransform(transform)
        move.SetInputData(small)
        move.Update()
        return move.GetOutput()

    points = vtk_to_numpy(small.GetPoints().GetData())
    ball = vtkSphereSource()
    ball.SetCenter(*points[points[:, 0].argmax()])
    ball.SetRadius(0.08 * size)
    ball.SetThetaResolution(32)
    ball.SetPhiResolution(24)
    ball.Update()
    steps = [(0.5 * size * i, 0.4 * size * j, 0.3 * size * k) for i in (0, 1)
             for j in (0, 1) for k in (0, 1)]  # fmt: skip
    return {
        "bunny00 x16 (Loop 2), one part": [big],
        "bunny00 + a sphere on its tip": [small, ball.GetOutput()],
        "4 bunny00 in a row, tips touching": [moved(0.9 * size * i, 0, 0) for i in range(4)],
        "8 overlapping bunny00": [moved(*step) for step in steps],
    }


def label_speed(name, parts, n, repeat):
    """One row of the label table: the fraction run with and without labels."""
    from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet

    blocks = vtkMultiBlockDataSet()
    for index, part in enumerate(parts):
        blocks.SetBlock(index, part)
    times = {False: [], True: []}
    stage = {False: [], True: []}
    for _ in range(repeat):
        for labels in (False, True):  # alternating
            voxelizer = slicemap.vtkSlicemapExactVoxelizer()
            voxelizer.SetInputData(blocks)
            voxelizer.SetDimensions(n, n, n)
            voxelizer.SetModeToSolid()
            voxelizer.SetLabelSource(voxelizer.LABELS_BLOCKS if labels else voxelizer.LABELS_NONE)
            voxelizer.GenerateVolumeFractionOn()
            voxelizer.Update()
            times[labels].append(voxelizer.GetStageSeconds("voxelize"))
            stage[labels].append(voxelizer.GetStageSeconds("fraction"))
    median = {key: statistics.median(values) for key, values in times.items()}
    fraction = {key: statistics.median(values) for key, values in stage.items()}
    triangles = sum(part.GetNumberOfPolys() for part in parts)
    print(
        f"| {name} | {len(parts)} | {triangles:,} | {n}^3 | {median[False]:.3f} | "
        f"{median[True]:.3f} | {fraction[False]:.3f} | {fraction[True]:.3f} | "
        f"{median[True] / median[False]:.2f}x |"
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
    parser.add_argument("--labels-only", action="store_true", help="the label table alone")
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
    if not args.labels_only:
        tables(voxelizer, meshes, args)
    print("| input | parts | triangles | grid | fractions s | with labels s | "
          "fraction stage s | with labels s | labels / none |")  # fmt: skip
    print("|---|---:|---:|---|---:|---:|---:|---:|---:|")
    for name, parts in label_inputs(meshes["bunny00 x16 (Loop 2)"], meshes["bunny00"]).items():
        for n in args.sizes:
            label_speed(name, parts, n, args.repeat)


def tables(voxelizer, meshes, args):
    """The speed and convergence tables."""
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
    print()


if __name__ == "__main__":
    main()
