# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Volume estimation: the volume a closed mesh encloses, from its solid
voxels, with a bracket guaranteed for closed meshes (``slicemap volume`` and
``slicemap.pyvista.volume``)."""

from .pipeline import GRIDS, WarningCollector, create_voxelizer, update


def adaptive_volume(filt, error=ValueError):
    """Volume inside from an updated solid voxelizer (GetSolidVolume()): on the
    adaptive grid each column holds count_c solid slices of thickness
    (far_c - near_c) / ns, times the column's cross-section area."""
    volume = filt.GetSolidVolume()
    if volume < 0:
        raise error("the volume needs a solid voxelization")
    return volume


def run_voxelizer(filt, error=RuntimeError):
    """Update `filt`, raising `error` with the filter's message when it fails;
    its warnings are collected, not printed. Returns them."""
    warnings = WarningCollector(filt, echo=False)
    try:
        update(filt, error=error, prefix="voxelization failed: ", scalars=True)
    finally:
        warnings.remove()
    return warnings.messages


def _uniform_volumes(mesh, dims, backend, fill, allow_open, run, error):
    """The solid and conservative occupancy (bool arrays) on one grid, the
    grid's bounds and dims, the fill rule (a FILLS key), the mesh's open edges
    and the voxelizing seconds. An open mesh raises `error` after the solid
    run unless `allow_open`."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    volumes, bounds, seconds = {}, None, 0.0
    for mode in ("solid", "conservative"):
        filt = create_voxelizer(backend, dims, mode, fill, bounds)
        filt.SetInputData(mesh)
        run(filt)
        volumes[mode] = vtk_to_numpy(filt.GetOutput().GetPointData().GetScalars()).astype(bool)
        seconds += filt.GetStageSeconds("voxelize")
        if bounds is None:  # the conservative run on the solid run's grid
            bounds = [0.0] * 6
            filt.GetGridBounds(bounds)
            dims = list(filt.GetResolvedDimensions())
            fill = filt.GetFillRuleAsString().lower()
            open_edges = filt.GetNumberOfOpenEdges()
            if open_edges > 0 and not allow_open:
                raise error(
                    f"the mesh has {open_edges} open or non-manifold edges: the "
                    "volume of an open mesh is undefined and no bracket holds "
                    "(--allow-open estimates it anyway, without a guarantee)"
                )
    return volumes, bounds, dims, fill, open_edges, seconds


def estimate_volume(
    mesh,
    dims=None,
    backend="auto",
    grid="uniform",
    adaptive_dims=None,
    fill=None,
    allow_open=True,
    run=run_voxelizer,
    error=RuntimeError,
):
    """Volume of a closed mesh from its solid slicemap, with a guaranteed bracket.

    The uniform estimate counts voxels whose center is inside (solid mode); the
    adaptive one sums each column's solid slices, spread between its near and
    far crossing. A uniform voxel that no triangle touches (conservative mode)
    lies wholly inside or outside, so the true volume lies in [lower, upper]:
    lower = solid voxels no triangle touches, upper = lower + every touched
    voxel; error_bound = the larger distance from the estimate to either end.
    That holds for closed meshes only ("guaranteed": open_edges == 0): an open
    mesh has no inside, and its estimates need not even lie in the bracket
    (with `allow_open` False it raises `error` instead). `dims` default to the
    voxelizer's (LongestDimension along the longest side). The adaptive
    estimate uses `adaptive_dims`, by default `dims` when given, else the
    uniform grid's bits on four times the columns (2 NX x 2 NY x NZ / 4).
    Solids fill by `fill` (default the voxelizer's, nonzero): nonzero gives
    the volume of the union of overlapping closed parts (vtkMassProperties
    counts an overlap twice), parity drops the overlaps. `run(filt)` updates a
    voxelizer (raising on failure). Returns a dict.
    """
    import numpy as np

    volumes, bounds, uniform_dims, fill, open_edges, seconds = _uniform_volumes(
        mesh, dims, backend, fill, allow_open, run, error
    )
    voxel = float(
        np.prod([(bounds[2 * a + 1] - bounds[2 * a]) / uniform_dims[a] for a in range(3)])
    )
    inside, shell = volumes["solid"], volumes["conservative"]
    uniform = float(inside.sum()) * voxel
    estimate = uniform
    if adaptive_dims is None:
        adaptive_dims = dims or [
            2 * uniform_dims[0],
            2 * uniform_dims[1],
            max(1, uniform_dims[2] // 4),
        ]
    adaptive_dims = list(adaptive_dims)
    if grid == "adaptive":
        filt = create_voxelizer(backend, adaptive_dims, "solid", fill, bounds)
        filt.SetInputData(mesh)
        filt.SetGridType(GRIDS["adaptive"])
        filt.GenerateAdaptiveGridOff()
        filt.CheckClosedOff()
        run(filt)
        estimate = adaptive_volume(filt, error)
        seconds += filt.GetStageSeconds("voxelize")
    lower = float((inside & ~shell).sum()) * voxel
    upper = lower + float(shell.sum()) * voxel
    return {
        "volume": estimate,
        "error_bound": max(estimate - lower, upper - estimate, 0.0),
        "lower": lower,
        "upper": upper,
        "guaranteed": open_edges == 0,
        "uniform_volume": uniform,
        "voxel_volume": voxel,
        "dims": uniform_dims,
        **({"adaptive_dims": adaptive_dims} if grid == "adaptive" else {}),
        "bounds": bounds,
        "open_edges": open_edges,
        "fill": fill,
        "voxelize_seconds": seconds,
    }
