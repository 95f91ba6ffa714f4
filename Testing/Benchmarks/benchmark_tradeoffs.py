#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Accuracy against speed: resolution x mode x mesh, GPU slicemap against the
exact CGAL reference on the same grid.

Modes: surface (one axis), surface fused over x, y, z (OR), conservative;
solid (one axis), solid fused (2-of-3 vote), and solid on the adaptive grid
(each column's slices spread between its near and far crossing) with the same
dims and, at the same bit budget, with 2N x 2N x N/4 dims. For the surface family the
reference is the exact conservative shell (every voxel a triangle touches):
"missed" is the fraction of it a mode does not set, "extra" the fraction it
sets outside it, IoU their overlap. For the solid family the reference is the
exact solid on the same grid (IoU, FP, FN; adaptive: the exact adaptive grid)
and the volume error is the solid count times the voxel volume (adaptive: the
sum of each column's solid slices) against vtkMassProperties' volume.
Seconds are medians of --repeat runs of the "voxelize" stage (GL context
excluded); memory is the peak RSS the run added (MiB).

    /usr/bin/python3 Testing/Benchmarks/benchmark_tradeoffs.py --data build/Data/meshes \\
        --table docs/tradeoffs.md --plot docs/tradeoffs.png
"""

import argparse
import os
import platform
import statistics
import sys

import numpy as np
import vtk
from vtkmodules.util.numpy_support import vtk_to_numpy

import slicemap
from slicemap.pipeline import GRIDS, MODES
from slicemap.scenes import read_mesh
from slicemap.volume import adaptive_volume

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_voxelize import gl_renderer, print_table, reset_peak, rss_mib  # noqa: E402

SURFACE, SOLID, CONSERVATIVE = MODES["surface"], MODES["solid"], MODES["conservative"]
RUNS = [  # name, filter mode, fuse, grid (0 uniform, 1 adaptive, 2 adaptive 2N x 2N x N/4)
    ("surface", SURFACE, False, 0),
    ("surface xyz", SURFACE, True, 0),
    ("conservative", CONSERVATIVE, False, 0),
    ("solid", SOLID, False, 0),
    ("solid xyz", SOLID, True, 0),
    ("solid adaptive", SOLID, False, 1),
    ("solid adaptive 2Nx2NxN/4", SOLID, False, 2),
]


def occupancy(filt):
    return vtk_to_numpy(filt.GetOutput().GetPointData().GetScalars()).astype(bool)


def run(cls, mesh, dims, mode, fuse, bounds=None, repeat=1, adaptive=False):
    filt = cls()
    filt.SetInputData(mesh)
    filt.SetDimensions(*dims)
    filt.SetMode(mode)
    filt.SetFillRuleToParity()
    filt.SetFuseAxes(fuse)
    filt.SetGridType(GRIDS["adaptive" if adaptive else "uniform"])
    filt.GenerateAdaptiveGridOff()
    filt.CheckClosedOff()
    if bounds:
        filt.SetModelBounds(*bounds)
    times, memory = [], 0.0
    for _ in range(repeat):
        filt.Modified()
        reset_peak()
        before = rss_mib("VmRSS")
        filt.Update()
        memory = max(memory, rss_mib("VmHWM") - before)
        times.append(filt.GetStageSeconds("voxelize"))
    grid = [0.0] * 6
    filt.GetGridBounds(grid)
    return filt, statistics.median(times), memory, grid


STYLES = {
    "surface": "o-",
    "surface xyz": "s-",
    "conservative": "^-",
    "solid": "o-",
    "solid xyz": "s-",
    "solid adaptive": "d--",
    "solid adaptive 2Nx2NxN/4": "v:",
}


def plot(curves, mesh_names, sizes, path):
    """Time against error, one curve per (mesh, mode); the legends sit below
    the axes, so that no point is hidden behind them."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 5.6))
    colors = {name: c for name, c in zip(mesh_names, ("C0", "C1", "C2"))}
    for (name, label), points in curves.items():
        ax = right if label.startswith("solid") else left
        xs = [p[0] for p in points]
        ys = [max(p[1], 1e-6) for p in points]
        ax.plot(
            xs,
            ys,
            STYLES[label],
            color=colors[name],
            label=f"{label}, {name}",
            alpha=0.85,
            markersize=4,
        )
    left.set_title("surface modes: missed fraction of the exact conservative shell", fontsize=9)
    right.set_title("solid modes: volume error against the mesh volume", fontsize=9)
    for ax in (left, right):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(f"seconds (voxelize; sizes {', '.join(map(str, sizes))} cubed)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6, ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.16))
    left.set_ylabel("error (1e-6 = none)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def replot(table, path):
    """Redraw the plot from a table this script wrote (no measuring): the
    surface family's missed fraction is FN / shell, the shell being
    (FN + IoU * FP) / (1 - IoU) voxels."""
    curves, names, sizes = {}, [], []
    with open(table) as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) != 10 or not cells[1].isdigit():
                continue
            name, _, grid, label, seconds, _, iou, fn, fp, verr = cells
            iou, fn, fp = float(iou), int(fn), int(fp)
            if label.startswith("solid"):
                error = float(verr.rstrip("%")) / 100
            else:
                error = 0.0 if fn == 0 else fn * (1 - iou) / (fn + iou * fp)
            curves.setdefault((name, label), []).append((float(seconds), error))
            names += [name] if name not in names else []
            size = int(grid.split("^")[0])
            sizes += [size] if size not in sizes else []
    plot(curves, names, sizes, path)


def load_meshes(data):
    """(name, mesh) of bunny00, armadillo and bunny00 Loop-subdivided twice;
    the GL context and shaders are made once here."""
    meshes = []
    for name in ("bunny00", "armadillo"):
        meshes.append((name, read_mesh(os.path.join(data, name + ".off"))))
    dense = vtk.vtkLoopSubdivisionFilter()
    dense.SetInputData(meshes[0][1])
    dense.SetNumberOfSubdivisions(2)
    dense.Update()
    meshes.append(("bunny00 x16 (Loop 2)", dense.GetOutput()))
    warm = slicemap.vtkSlicemapVoxelizer()
    warm.SetInputData(meshes[0][1])
    for mode in MODES.values():
        warm.SetMode(mode)
        warm.Update()
    warm.SetMode(SOLID)
    warm.SetGridTypeToAdaptive()
    warm.Update()
    return meshes


def measure(meshes, args):
    """The table's rows and the plot's curves, every mode of RUNS on every mesh and size."""
    rows, curves = [], {}
    for name, mesh in meshes:
        mass = vtk.vtkMassProperties()
        mass.SetInputData(mesh)
        mass.Update()
        true_volume = mass.GetVolume()
        for n in args.sizes:
            dims = (n, n, n)
            _, _, _, bounds = run(
                slicemap.vtkSlicemapExactVoxelizer, mesh, dims, CONSERVATIVE, False
            )
            shell = occupancy(
                run(slicemap.vtkSlicemapExactVoxelizer, mesh, dims, CONSERVATIVE, False, bounds)[0]
            )
            voxel = np.prod([(bounds[2 * a + 1] - bounds[2 * a]) / n for a in range(3)])
            for label, mode, fuse, grid in RUNS:
                grid_dims = (2 * n, 2 * n, max(1, n // 4)) if grid == 2 else dims
                # the 2N x 2N x N/4 grid has the same bounds along z (empty columns only)
                filt, seconds, memory, _ = run(
                    slicemap.vtkSlicemapVoxelizer,
                    mesh,
                    grid_dims,
                    mode,
                    fuse,
                    bounds,
                    args.repeat,
                    grid > 0,
                )
                mine = occupancy(filt)
                if mode == SOLID:
                    ref = occupancy(
                        run(
                            slicemap.vtkSlicemapExactVoxelizer,
                            mesh,
                            grid_dims,
                            SOLID,
                            fuse,
                            bounds,
                            adaptive=grid > 0,
                        )[0]
                    )
                else:
                    ref = shell
                fn = int((ref & ~mine).sum())
                fp = int((mine & ~ref).sum())
                iou = (mine & ref).sum() / max(1, (mine | ref).sum())
                estimate = adaptive_volume(filt) if grid else mine.sum() * voxel
                volume_error = abs(estimate - true_volume) / true_volume if mode == SOLID else None
                error = volume_error if mode == SOLID else fn / max(1, ref.sum())
                rows.append(
                    (
                        name,
                        mesh.GetNumberOfCells(),
                        f"{n}^3" + (f" ({'x'.join(map(str, grid_dims))})" if grid == 2 else ""),
                        label,
                        seconds,
                        memory,
                        iou,
                        fn,
                        fp,
                        volume_error,
                    )
                )
                curves.setdefault((name, label), []).append((seconds, error))
    return rows, curves


def report(rows, args):
    """Print the table (and write it to --table)."""
    lines = [
        f"Machine: {os.cpu_count()} cores ({platform.machine()}); GL renderer: {gl_renderer()}.",
        "",
        "| mesh | triangles | grid | mode | seconds | memory MiB | IoU | FN | FP | volume error |",
        "|---|---:|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    for name, tris, grid, label, seconds, memory, iou, fn, fp, verr in rows:
        lines.append(
            f"| {name} | {tris} | {grid} | {label} | {seconds:.3f} | {memory:.0f} | "
            f"{iou:.4f} | {fn} | {fp} | "
            f"{'' if verr is None else f'{100 * verr:.3f}%'} |"
        )
    print_table(lines, args.table, __file__)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", default=None, help="folder of CGAL's .off meshes")
    parser.add_argument("--sizes", type=int, nargs="+", default=[64, 128, 256])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--table", default=None, help="write the Markdown table here too")
    parser.add_argument("--plot", default=None, help="write the PNG plot here")
    parser.add_argument(
        "--replot",
        default=None,
        metavar="TABLE",
        help="only redraw --plot from a table this script wrote (no --data)",
    )
    args = parser.parse_args()
    if args.replot:
        if not args.plot:
            parser.error("--replot needs --plot")
        return replot(args.replot, args.plot)
    if not args.data:
        parser.error("--data is required")
    meshes = load_meshes(args.data)
    rows, curves = measure(meshes, args)
    report(rows, args)
    if args.plot:
        plot(curves, [m[0] for m in meshes], args.sizes, args.plot)


if __name__ == "__main__":
    main()
