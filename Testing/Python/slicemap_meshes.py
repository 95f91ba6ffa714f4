# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Triangle meshes as numpy arrays (V: points, F: triangles) for the winding
tests and benchmark: conversions to and from vtkPolyData, the damage that
open meshes bring (holes, cut caps, soups, T-junction cracks, flips), the
voxel centres of a grid and the voxelizers' occupancy in the same order."""

import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy

from slicemap import pipeline


def arrays(mesh):
    """(V, F) of a polydata (triangulated first)."""
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputData(mesh)
    triangles.Update()
    out = triangles.GetOutput()
    V = vtk_to_numpy(out.GetPoints().GetData()).astype(np.float64)
    F = vtk_to_numpy(out.GetPolys().GetConnectivityArray()).reshape(-1, 3).astype(np.int64)
    return V, F


def polydata(V, F):
    """A polydata of points V and triangles F."""
    mesh = vtk.vtkPolyData()
    points = vtk.vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(V, dtype=np.float64), deep=1))
    mesh.SetPoints(points)
    cells = vtk.vtkCellArray()
    ids = numpy_to_vtkIdTypeArray(np.ascontiguousarray(F, dtype=np.int64).reshape(-1), deep=1)
    cells.SetData(3, ids)
    mesh.SetPolys(cells)
    return mesh


def removed(F, fraction, rng):
    """F without a random `fraction` of its triangles (at least one)."""
    drop = rng.permutation(len(F))[: max(1, int(round(fraction * len(F))))]
    return np.delete(F, drop, axis=0)


def cut(V, F, axis=2, at=0.6):
    """F without the triangles whose centroid lies above the plane at fraction
    `at` of the mesh's extent along `axis` (a cap cut off)."""
    low, high = V[:, axis].min(), V[:, axis].max()
    return F[V[F].mean(axis=1)[:, axis] <= low + at * (high - low)]


def soup(V, F):
    """Every triangle with its own three points."""
    return V[F.reshape(-1)].copy(), np.arange(3 * len(F), dtype=np.int64).reshape(-1, 3)


def cracked(V, F, fraction, rng):
    """T-junction cracks: a random `fraction` of the triangles split at the
    midpoint of one of their edges (a new point each), the neighbour across
    that edge left unsplit."""
    split = rng.random(len(F)) < fraction
    S = F[split]
    rows, edge = np.arange(len(S)), rng.integers(0, 3, len(S))
    a, b, c = (S[rows, (edge + shift) % 3] for shift in range(3))
    m = len(V) + rows
    halves = np.concatenate([np.stack([a, m, c], 1), np.stack([m, b, c], 1)])
    return np.vstack([V, 0.5 * (V[a] + V[b])]), np.vstack([F[~split], halves])


def flipped(F, fraction, rng):
    """F with a random `fraction` of its triangles reversed."""
    F = F.copy()
    flip = rng.random(len(F)) < fraction
    F[flip] = F[flip][:, ::-1]
    return F


def voxelize(V, F, backend, fill, dims, bounds, axis=2, voxelizer=None):
    """(occupancy, filter) of the solid of (V, F) on `dims` over `bounds` (the
    grid's bounds), occupancy flat with x fastest (as `centres`; empty when
    the update failed)."""
    filt = voxelizer or pipeline.create_voxelizer(backend)
    filt.SetInputData(polydata(V, F))
    filt.SetDimensions(*dims)
    filt.SetModelBounds(*bounds)
    filt.SetMode(pipeline.MODES["solid"])
    filt.SetFillRule(pipeline.FILLS[fill])
    filt.SetSlicingAxis(axis)
    filt.Modified()
    filt.Update()
    scalars = filt.GetOutput().GetPointData().GetScalars()
    if scalars is None:  # the update failed
        return np.zeros(0, dtype=bool), filt
    return vtk_to_numpy(scalars) != 0, filt


def centres(image):
    """The voxel centres of a voxelizer's output, x fastest, as (n, 3)."""
    nx, ny, nz = image.GetDimensions()
    origin, spacing = np.array(image.GetOrigin()), np.array(image.GetSpacing())
    k, j, i = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    return origin + np.stack([i, j, k], axis=-1).reshape(-1, 3) * spacing
