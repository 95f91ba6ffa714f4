#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Volume from the solid slicemap: uniform against adaptive (deformed) grids at
the same bit budget, on CGAL's closed meshes.

For a budget of N^3 bits the uniform grid is N x N x N voxels; the adaptive
grid is either N x N x N (the same columns, each column's N slices spread
between its own near and far crossing), or 1.41N x 1.41N x N/2 and
2N x 2N x N/4 (the bits the adaptive slices save in depth spent on two and
four times as many columns). Each
mesh is voxelized in --poses random rigid placements (fixed seeds) and the
relative volume error against vtkMassProperties is summarized by its root
mean square over the poses (a single pose's error has a random sign and can
cancel by luck). Seconds are the median "voxelize" stage.

    /usr/bin/python3 Testing/Benchmarks/benchmark_volume.py --data build/Data/meshes \\
        --table docs/volume.md
"""

import argparse
import math
import os
import platform
import statistics

import numpy as np
import vtk
from benchmark_voxelize import print_table  # the script's folder is on sys.path

import slicemap
from slicemap.scenes import read_mesh
from slicemap.volume import adaptive_volume

MESHES = ("bunny00", "armadillo", "elephant")  # closed CGAL meshes


def placed(mesh, seed):
    """The mesh turned by a random rotation (fixed seed) about its center."""
    rng = np.random.default_rng(seed)
    transform = vtk.vtkTransform()
    center = [0.5 * (mesh.GetBounds()[2 * a] + mesh.GetBounds()[2 * a + 1]) for a in range(3)]
    transform.Translate(*center)
    axis = rng.normal(size=3)
    transform.RotateWXYZ(float(rng.uniform(0, 360)), *axis)
    transform.Translate(*[-c for c in center])
    move = vtk.vtkTransformPolyDataFilter()
    move.SetInputData(mesh)
    move.SetTransform(transform)
    move.Update()
    return move.GetOutput()


def solid_volume(mesh, dims, adaptive):
    filt = slicemap.vtkSlicemapVoxelizer()
    filt.SetInputData(mesh)
    filt.SetDimensions(*dims)
    filt.SetModeToSolid()
    filt.SetFillRuleToParity()
    filt.CheckClosedOff()
    filt.SetGridType(1 if adaptive else 0)
    filt.GenerateAdaptiveGridOff()
    filt.Update()
    if adaptive:
        volume = adaptive_volume(filt)
    else:
        spacing = filt.GetOutput().GetSpacing()
        volume = filt.GetNumberOfOccupiedVoxels() * spacing[0] * spacing[1] * spacing[2]
    return volume, filt.GetStageSeconds("voxelize")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", required=True, help="folder of CGAL's .off meshes")
    parser.add_argument("--sizes", type=int, nargs="+", default=[64, 128, 256])
    parser.add_argument("--poses", type=int, default=8)
    parser.add_argument("--table", default=None, help="write the Markdown table here too")
    args = parser.parse_args()

    layouts = [  # label, dims from N, adaptive
        ("uniform N^3", lambda n: (n, n, n), False),
        ("adaptive N^3", lambda n: (n, n, n), True),
        (
            "adaptive 1.41N x 1.41N x N/2",
            lambda n: (round(math.sqrt(2) * n), round(math.sqrt(2) * n), max(1, n // 2)),
            True,
        ),
        ("adaptive 2N x 2N x N/4", lambda n: (2 * n, 2 * n, max(1, n // 4)), True),
    ]
    lines = [
        f"Machine: {os.cpu_count()} cores ({platform.machine()}); {args.poses} random poses a "
        "mesh; error = RMS of the relative volume error over the poses.",
        "",
        "| mesh | bits | layout | RMS volume error | max error | seconds | uniform / this |",
        "|---|---|---|---:|---:|---:|---:|",
    ]
    ratios = {label: [] for label, _, _ in layouts[1:]}
    for name in MESHES:
        mesh = read_mesh(os.path.join(args.data, name + ".off"))
        poses = [placed(mesh, seed) for seed in range(args.poses)]
        truths = []
        for pose in poses:
            mass = vtk.vtkMassProperties()
            mass.SetInputData(pose)
            mass.Update()
            truths.append(mass.GetVolume())
        for n in args.sizes:
            uniform_rms = None
            for label, dims_of, adaptive in layouts:
                errors, seconds = [], []
                for pose, truth in zip(poses, truths):
                    volume, t = solid_volume(pose, dims_of(n), adaptive)
                    errors.append((volume - truth) / truth)
                    seconds.append(t)
                rms = math.sqrt(sum(e * e for e in errors) / len(errors))
                if uniform_rms is None:
                    uniform_rms = rms
                    ratio = ""
                else:
                    ratios[label].append(uniform_rms / rms)
                    ratio = f"{uniform_rms / rms:.1f}x"
                dims = "x".join(map(str, dims_of(n)))
                lines.append(
                    f"| {name} | {n}^3 | {label} ({dims}) | {100 * rms:.4f}% | "
                    f"{100 * max(map(abs, errors)):.4f}% | "
                    f"{statistics.median(seconds):.3f} | {ratio} |"
                )
                print(lines[-1], flush=True)
    lines.append("")
    for label, values in ratios.items():
        geometric = math.exp(sum(map(math.log, values)) / len(values))
        lines.append(
            f"{label}: uniform error / adaptive error, geometric mean over meshes and "
            f"sizes {geometric:.1f}x (min {min(values):.1f}x, max {max(values):.1f}x)."
        )
    print_table(lines, args.table, __file__)


if __name__ == "__main__":
    main()
