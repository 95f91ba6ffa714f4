# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""A slice of the signed distance of CGAL's bunny (exact backend, band 3
and the whole grid side by side) with its zero level (the contour of the
sampled distance, black) over the mesh's own cross-section (the triangles cut
by the slice's plane, white): the picture of docs/distance-bunny.png.

    /usr/bin/python3 Examples/Python/distance_slice.py --mesh build/Data/meshes/bunny00.off \
        [--size 128] [-o distance-bunny.png]
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkPlane  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkCutter  # noqa: E402

import slicemap  # noqa: E402
from slicemap.scenes import read_mesh  # noqa: E402


def distance(mesh, size, band):
    voxelizer = slicemap.vtkSlicemapExactVoxelizer()
    voxelizer.SetInputData(mesh)
    voxelizer.SetLongestDimension(size)
    voxelizer.SetModeToSolid()
    voxelizer.GenerateSignedDistanceOn()
    if band == "all":
        voxelizer.SetDistanceBandToAll()
    else:
        voxelizer.SetDistanceBand(band)
    voxelizer.Update()
    image = voxelizer.GetOutput()
    values = vtk_to_numpy(image.GetPointData().GetArray("SignedDistance"))
    return image, values.reshape(image.GetDimensions(), order="F")


def section(mesh, z):
    """The mesh's cross-section by the plane at height z, as 2D segments."""
    plane = vtkPlane()
    plane.SetOrigin(0.0, 0.0, z)
    plane.SetNormal(0.0, 0.0, 1.0)
    cutter = vtkCutter()
    cutter.SetInputData(mesh)
    cutter.SetCutFunction(plane)
    cutter.Update()
    cut = cutter.GetOutput()
    points = vtk_to_numpy(cut.GetPoints().GetData())[:, :2]
    lines = vtk_to_numpy(cut.GetLines().GetConnectivityArray()).reshape(-1, 2)
    return points[lines]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--mesh", default="build/Data/meshes/bunny00.off")
    parser.add_argument("--size", type=int, default=128)
    parser.add_argument("-o", "--output", default="distance-bunny.png")
    args = parser.parse_args()
    mesh = read_mesh(args.mesh)
    figure, axes = plt.subplots(1, 2, figsize=(11, 5.2), constrained_layout=True)
    for axis, band in zip(axes, (3.0, "all")):
        image, values = distance(mesh, args.size, band)
        k = values.shape[2] // 2
        origin, spacing = image.GetOrigin(), image.GetSpacing()
        z = origin[2] + k * spacing[2]
        xs = origin[0] + spacing[0] * np.arange(values.shape[0])
        ys = origin[1] + spacing[1] * np.arange(values.shape[1])
        limit = np.abs(values[:, :, k]).max()
        shown = axis.pcolormesh(
            xs, ys, values[:, :, k].T, cmap="RdBu", vmin=-limit, vmax=limit, shading="nearest"
        )
        axis.contour(xs, ys, values[:, :, k].T, levels=[0.0], colors="black", linewidths=1.6)
        axis.add_collection(LineCollection(section(mesh, z), colors="white", linewidths=0.7))
        axis.set_aspect("equal")
        axis.set_title(
            f"band {band:g} voxels (clamped beyond)" if band != "all" else "band all (whole grid)"
        )
        figure.colorbar(shown, ax=axis, label="SignedDistance (world units; < 0 inside)")
    figure.suptitle(
        f"bunny00, {args.size} voxels along its longest side, slice z = {z:.4f}: the zero "
        "level (black) over the mesh's cross-section (white)"
    )
    figure.savefig(args.output, dpi=90)
    print(args.output)


if __name__ == "__main__":
    main()
