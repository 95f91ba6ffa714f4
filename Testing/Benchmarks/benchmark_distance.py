#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Narrow-band signed distance: ours (GenerateSignedDistance, exact backend)
against OpenVDB's meshToLevelSet and libigl's signed_distance, same grid,
same run.

Prints a Markdown table a grid size: median seconds over --repeat runs of
our whole update on cubic voxels ("voxelize": input polydata to the finished solid and
distance) and of its "distance" stage; OpenVDB's
pyopenvdb.FloatGrid.createLevelSetFromPolygons with the same voxel size, the
points moved so that its voxel centres are ours, and half-width 3 (its
time, the ratio to ours: goal at least 5x; its sign errors: voxel centres
where its value < 0 differs from our exact solid's Occupancy, compared slab
by slab over the whole grid); libigl's igl.signed_distance (pseudonormal
sign, told the band's bounds) at our band's voxel centres (at most
--igl-points of them, a fixed-seed sample: its time, the largest |difference|
of the distances, in voxels, and its sign errors against Occupancy). Scene: the bunny
of benchmark_fill.py (CGAL's bunny00 after two Loop subdivisions, 1.2M
triangles). Run with libigl importable (the venv of scripts/igl-venv.sh,
which sees Debian's python3-openvdb):

    build/igl-venv/bin/python Testing/Benchmarks/benchmark_distance.py --data build/Data/meshes
"""

import argparse
import os
import platform
import statistics
import subprocess
import sys
import time

import numpy as np
from benchmark_fill import bunny  # the script's folder is on sys.path
from vtkmodules.util.numpy_support import vtk_to_numpy

import slicemap

GOAL = 5.0
BAND = 3.0
SLAB = 64  # z slices of OpenVDB's grid copied at once for the sign comparison


def cubic_grid(mesh, n):
    """Dimensions and bounds of cubic voxels, n along the longest side of the
    mesh's bounds grown by a voxel each side (OpenVDB's voxels are cubes)."""
    bounds = np.array(mesh.GetBounds()).reshape(3, 2)
    h = (bounds[:, 1] - bounds[:, 0]).max() / (n - 2)
    dims = np.ceil((bounds[:, 1] - bounds[:, 0]) / h).astype(int) + 2
    centre = bounds.mean(axis=1)
    lo, hi = centre - 0.5 * dims * h, centre + 0.5 * dims * h
    return [int(d) for d in dims], [float(v) for pair in zip(lo, hi) for v in pair]


def ours(mesh, n):
    """One exact update with the signed distance: the stages, the output."""
    voxelizer = slicemap.vtkSlicemapExactVoxelizer()
    voxelizer.SetInputData(mesh)
    dims, bounds = cubic_grid(mesh, n)
    voxelizer.SetDimensions(*dims)
    voxelizer.SetModelBounds(*bounds)
    voxelizer.SetModeToSolid()
    voxelizer.GenerateSignedDistanceOn()
    voxelizer.SetDistanceBand(BAND)
    voxelizer.Update()
    stages = {
        voxelizer.GetStageName(i): voxelizer.GetStageSeconds(i)
        for i in range(voxelizer.GetNumberOfStages())
    }
    return stages, voxelizer


def openvdb_level_set(vdb, points, triangles, origin, h):
    """OpenVDB's level set of the mesh, its voxel (i, j, k) at our centre
    origin + (i, j, k) h; its seconds."""
    shifted = points - origin
    t0 = time.perf_counter()
    grid = vdb.FloatGrid.createLevelSetFromPolygons(
        shifted,
        triangles=triangles,
        transform=vdb.createLinearTransform(voxelSize=h),
        halfWidth=BAND,
    )
    return grid, time.perf_counter() - t0


def sign_errors(grid, occupancy, dims):
    """Voxels where OpenVDB's value < 0 differs from Occupancy: (inside, outside)."""
    inside = outside = 0
    for z0 in range(0, dims[2], SLAB):
        depth = min(SLAB, dims[2] - z0)
        values = np.empty((dims[0], dims[1], depth), dtype=np.float32)
        grid.copyToArray(values, ijk=(0, 0, z0))
        theirs = values < 0
        solid = occupancy[:, :, z0 : z0 + depth]
        inside += int((theirs & ~solid).sum())
        outside += int((~theirs & solid).sum())
    return inside, outside


def measure(args, vdb, igl, mesh, points, triangles, n):
    seconds = {"ours": [], "distance": [], "openvdb": []}
    for _ in range(args.repeat):  # alternating: load changes hit both
        stages, voxelizer = ours(mesh, n)
        seconds["ours"].append(stages["voxelize"])
        seconds["distance"].append(stages["distance"])
        image = voxelizer.GetOutput()
        h = max(image.GetSpacing())
        origin = np.array(image.GetOrigin())
        grid, spent = openvdb_level_set(vdb, points, triangles, origin, h)
        seconds["openvdb"].append(spent)
    dims, image_spacing = image.GetDimensions(), image.GetSpacing()
    assert max(image_spacing) - min(image_spacing) < 1e-12 * h, image_spacing
    occupancy = vtk_to_numpy(image.GetPointData().GetArray("Occupancy")).reshape(dims, order="F")
    distance = vtk_to_numpy(image.GetPointData().GetArray("SignedDistance"))
    wrong_in, wrong_out = sign_errors(grid, occupancy == 1, dims)
    our_signs = int((np.signbit(distance) != (occupancy.ravel(order="F") == 1)).sum())
    band = np.nonzero(np.abs(distance) < BAND * h)[0]
    del voxelizer, image, grid
    sample = np.sort(np.random.default_rng(26).choice(band, min(len(band), args.igl_points), False))
    ijk = np.stack(np.unravel_index(sample, dims, order="F"), axis=1)
    centres = origin + ijk * np.array(image_spacing)
    t0 = time.perf_counter()
    signed = igl.signed_distance(
        centres,
        points,
        triangles.astype(np.int64),
        sign_type=igl.SIGNED_DISTANCE_TYPE_PSEUDONORMAL,
        lower_bound=-BAND * h,
        upper_bound=BAND * h,
    )[0]
    igl_seconds = time.perf_counter() - t0
    difference = float(np.abs(np.abs(signed) - np.abs(distance[sample])).max()) / h
    igl_signs = int((np.signbit(signed) != (occupancy.ravel(order="F")[sample] == 1)).sum())
    return {
        "n": n,
        "dims": dims,
        "band": len(band),
        "seconds": {key: statistics.median(values) for key, values in seconds.items()},
        "wrong": (wrong_in, wrong_out),
        "our_signs": our_signs,
        "igl": (len(sample), igl_seconds, difference, igl_signs),
    }


def row(m):
    s = m["seconds"]
    ratio = s["openvdb"] / s["ours"]
    verdict = "met" if ratio >= GOAL else "missed"
    points, igl_seconds, difference, igl_signs = m["igl"]
    return (
        f"| {'x'.join(map(str, m['dims']))} | {m['band']:,} | {s['ours']:.2f} | "
        f"{s['distance']:.2f} | {s['openvdb']:.2f} | {ratio:.2f}x ({verdict}) | "
        f"{m['wrong'][0]} in, {m['wrong'][1]} out | {m['our_signs']} | {points:,} | "
        f"{igl_seconds:.1f} | {difference:.2g} | {igl_signs} |"
    )


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="build/Data/meshes", help="folder of CGAL's meshes")
    parser.add_argument("--sizes", type=int, nargs="+", default=[256, 1024])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--igl-points", type=int, default=1_000_000)
    args = parser.parse_args()
    import igl
    import pyopenvdb as vdb

    mesh = bunny(args.data)
    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    triangles = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    triangles = np.ascontiguousarray(triangles, dtype=np.int32)
    uptime = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    print(f"# Signed distance, band {BAND:g}, {time.strftime('%Y-%m-%d %H:%M %Z')}")
    print(f"machine: {platform.node()}, {os.cpu_count()} cores; load: {uptime}")
    print(
        f"bunny00 after two Loop subdivisions, {len(triangles):,} triangles; medians of "
        f"{args.repeat} runs (ours and OpenVDB alternating); ours: exact backend, solid, "
        "nonzero; sign errors: voxel centres where the value's sign differs from our "
        "exact solid's Occupancy (ours: by construction)\n"
    )
    print(
        "| grid | band voxels | ours s | distance stage s | OpenVDB s | OpenVDB / ours (goal "
        f"{GOAL:g}x) | OpenVDB sign errors | our sign errors | libigl points | libigl s | "
        "libigl max abs diff (voxels) | libigl sign errors |"
    )
    print("|---|---:|---:|---:|---:|---|---|---:|---:|---:|---:|---:|")
    for n in args.sizes:
        print(row(measure(args, vdb, igl, mesh, points, triangles, n)))
        sys.stdout.flush()
    uptime = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    print(f"\nload at the end: {uptime}")


if __name__ == "__main__":
    main()
