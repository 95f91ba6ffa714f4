# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Volume estimation: the volume a mesh encloses, from its solid voxels (the
winding rule by default: an open mesh's winding solid), with a bracket
guaranteed for closed meshes (``slicemap volume`` and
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


def _refuse_open(fill, open_edges, allow_open, error):
    """Raise `error` for an open mesh under a rule that has no solid for it
    (parity, nonzero) unless `allow_open`; winding takes it."""
    if open_edges > 0 and fill != "winding" and not allow_open:
        raise error(
            f"the mesh has {open_edges} open or non-manifold edges: fill {fill} has "
            "no solid for an open mesh and no bracket holds (--allow-open "
            "estimates it anyway, without a guarantee; the default fill, "
            "winding, gives its winding solid's volume)"
        )


def _uniform_volumes(mesh, dims, backend, fill, allow_open, run, error):
    """The solid and conservative occupancy (bool arrays) on one grid, the
    grid's bounds and dims, the fill rule (a FILLS key), the mesh's open edges
    and boundary loops (-1 when not counted) and the voxelizing seconds. An
    open mesh raises `error` after the solid run under fill parity or nonzero
    unless `allow_open`."""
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
            fill = filt.GetResolvedFillRuleAsString().lower()
            open_edges = filt.GetNumberOfOpenEdges()
            loops = filt.GetNumberOfBoundaryLoops()
            _refuse_open(fill, open_edges, allow_open, error)
    return volumes, bounds, dims, fill, (open_edges, loops), seconds


def _adaptive_estimate(mesh, dims, backend, fill, bounds, open_edges, run, error):
    """The adaptive grid's solid volume and its voxelizing seconds; an open
    mesh's winding solid needs the uniform grid (`error`)."""
    if fill == "winding" and open_edges > 0:
        raise error(
            f"the adaptive grid has no winding solid of an open mesh ({open_edges} "
            "open edges): use the uniform grid (--grid uniform), or fill nonzero "
            "with allow_open (--fill nonzero --allow-open)"
        )
    filt = create_voxelizer(backend, dims, "solid", fill, bounds)
    filt.SetInputData(mesh)
    filt.SetGridType(GRIDS["adaptive"])
    filt.GenerateAdaptiveGridOff()
    filt.CheckClosedOff()
    run(filt)
    return adaptive_volume(filt, error), filt.GetStageSeconds("voxelize")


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
    """Volume of a mesh from its solid slicemap, with a bracket guaranteed for closed meshes.

    The uniform estimate counts voxels whose center is inside (solid mode); the
    adaptive one sums each column's solid slices, spread between its near and
    far crossing. A uniform voxel that no triangle touches (conservative mode)
    lies wholly inside or outside, so the true volume lies in [lower, upper]:
    lower = solid voxels no triangle touches, upper = lower + every touched
    voxel; error_bound = the larger distance from the estimate to either end.
    That holds for closed meshes only ("guaranteed": open_edges == 0). An open
    mesh has no inside of its own: the winding rule gives its winding solid's
    volume (where the generalized winding number exceeds 1/2; its holes are
    crossed by the level set w = 1/2, which no triangle touches, so the
    estimate need not lie in the bracket) with "guaranteed" False and its
    open edges and boundary loops named; parity and nonzero have no solid for
    it and raise `error` unless `allow_open`. `dims` default to the
    voxelizer's (LongestDimension along the longest side). The adaptive
    estimate uses `adaptive_dims`, by default `dims` when given, else the
    uniform grid's bits on four times the columns (2 NX x 2 NY x NZ / 4).
    Solids fill by `fill`, a FILLS key: 'winding' (the default: on a closed
    mesh the nonzero rule bit for bit, at no extra cost; on an open one the
    uniform grid only), 'nonzero' (the volume of the union of overlapping
    closed parts; vtkMassProperties counts an overlap twice) or 'parity'
    (drops the overlaps). `run(filt)` updates a voxelizer (raising on
    failure). Returns a dict.
    """
    import numpy as np

    volumes, bounds, uniform_dims, fill, (open_edges, loops), seconds = _uniform_volumes(
        mesh, dims, backend, fill or "winding", allow_open, run, error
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
        estimate, more = _adaptive_estimate(
            mesh, adaptive_dims, backend, fill, bounds, open_edges, run, error
        )
        seconds += more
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
        "boundary_loops": loops,
        "fill": fill,
        "voxelize_seconds": seconds,
    }
