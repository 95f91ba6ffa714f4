# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""PyVista entry points: ``voxelize`` returns a ``pyvista.ImageData``, ``volume``
the enclosed volume of a mesh (an open one's winding solid, not guaranteed).

Import it explicitly (``import slicemap.pyvista``); ``import slicemap`` does not
import pyvista. Both take any pyvista (or VTK) dataset, whose outer surface is
voxelized, or a mesh file name; arguments are checked, and a ``TypeError`` or
``ValueError`` naming the argument raised, before any work. The work is
``slicemap.simple.Voxelize`` and ``slicemap.volume.estimate_volume``; the
defaults are the voxelizer's, as everywhere (256 voxels along the longest
side, the mode and fill rule from the mesh: nonzero for a closed one, winding
for an open one).

PyVista 0.43 is the last one that runs on Debian 12's VTK 9.1 without pulling a
PyPI VTK in: ``pip install --no-deps pyvista==0.43.10 scooby pooch`` in a venv
made with ``--system-site-packages``.

Examples
--------
>>> import pyvista as pv
>>> from slicemap.pyvista import voxelize
>>> grid = voxelize(pv.Sphere(radius=1.0), dims=32, mode='solid')
>>> grid.dimensions
(32, 32, 32)
>>> 13500 < int(grid['Occupancy'].sum()) < 14700
True
>>> shell = grid.threshold(0.5, scalars='Occupancy')  # a pyvista filter
>>> shell.n_cells > 0
True
"""

import math
import numbers
import os

import pyvista as pv
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet, vtkDataSet, vtkPolyData
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter

from . import simple
from .pipeline import (
    BACKENDS,
    FILLS,
    MODES,
    check_bounds,
    check_choice,
    label_options,
    set_attributes,
    set_distance,
    set_fraction,
    update,
)
from .progress import Progress
from .scenes import read_mesh
from .volume import estimate_volume


def _surface(mesh):
    """`mesh` (a dataset or a file name) as vtkPolyData with cells."""
    if isinstance(mesh, (str, os.PathLike)):
        path = os.fspath(mesh)
        if not os.path.isfile(path):
            raise FileNotFoundError(f"mesh: no such file: {path!r}")
        return read_mesh(path)
    if isinstance(mesh, vtkCompositeDataSet):
        return mesh  # the voxelizer appends its leaves (their outer surfaces)
    if not isinstance(mesh, vtkDataSet):
        raise TypeError(
            f"mesh must be a pyvista or VTK dataset or a file name, not {type(mesh).__name__}"
        )
    if mesh.GetNumberOfCells() == 0:
        raise ValueError("mesh has no cells")
    if isinstance(mesh, vtkPolyData):
        return mesh
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputData(mesh)
    return update(surface, error=ValueError, prefix="mesh: its outer surface: ")


def _positive(value, name, kind):
    """One positive number of `kind` or three, as a list of 3."""
    values = list(value) if isinstance(value, (list, tuple)) else [value] * 3
    if len(values) != 3 or not all(isinstance(v, kind) and not isinstance(v, bool) for v in values):
        raise TypeError(f"{name} must be a positive {kind.__name__} or 3 of them, not {value!r}")
    if not all(v > 0 and math.isfinite(v) for v in values):
        raise ValueError(f"{name} must be positive, not {value!r}")
    return values


def _grid(surface, dims, spacing, bounds, padding):
    """Dims (None: the voxelizer's default), bounds and padding for the
    voxelizer: `spacing` becomes dims and bounds that give exactly that voxel
    size (the padding included)."""
    if dims is not None and spacing is not None:
        raise ValueError("give dims or spacing, not both")
    if dims is not None:
        return _positive(dims, "dims", numbers.Integral), bounds, padding
    if spacing is None:
        return None, bounds, padding
    box = bounds or surface.GetBounds()
    spacing = [float(s) for s in _positive(spacing, "spacing", numbers.Real)]
    pad = 0 if bounds else padding
    dims, grown = [], []
    for a in range(3):
        n = max(1, math.ceil((box[2 * a + 1] - box[2 * a]) / spacing[a] + 2 * pad))
        center = 0.5 * (box[2 * a] + box[2 * a + 1])
        dims.append(int(n))
        grown += [center - 0.5 * n * spacing[a], center + 0.5 * n * spacing[a]]
    return dims, grown, 0


def _voxelize_arguments(mesh, dims, spacing, mode, fill, backend, bounds, padding, progress_bar):
    """voxelize's arguments checked (TypeError or ValueError naming the
    argument, FileNotFoundError for a missing mesh file) before any work, as
    the keyword arguments of simple.Voxelize."""
    if isinstance(padding, bool) or not isinstance(padding, numbers.Real) or not padding >= 0:
        raise ValueError(f"padding must be a number of voxels >= 0, not {padding!r}")
    if not isinstance(progress_bar, bool):
        raise TypeError(f"progress_bar must be True or False, not {progress_bar!r}")
    if mode is not None:
        check_choice(mode, MODES, "mode")
    if fill is not None:
        check_choice(fill, FILLS, "fill")
    check_choice(backend, BACKENDS, "backend")
    surface = _surface(mesh)
    dims, bounds, padding = _grid(surface, dims, spacing, check_bounds(bounds, "bounds"), padding)
    return {
        "Input": surface,
        "Dimensions": dims,
        "ModelBounds": bounds,
        "Mode": mode,
        "FillRule": fill,
        "Backend": backend,
        "BoundsPadding": padding,
    }


def _label_arguments(labels, label_array, overlap):
    """voxelize's label arguments checked (named as voxelize names them) before any
    work, as the keyword arguments of simple.Voxelize."""
    names = ("labels", "label_array", "overlap")
    source, array, policy, priority = label_options(labels, label_array, overlap, names)
    if policy == "priority":
        policy += "=" + ",".join(str(label) for label in priority)
    return {"Labels": source, "LabelArray": array, "Overlap": policy}


def voxelize(
    mesh,
    dims=None,
    spacing=None,
    mode=None,
    fill=None,
    backend="auto",
    bounds=None,
    padding=1,
    progress_bar=False,
    labels=None,
    label_array=None,
    overlap=None,
    attributes=None,
    attribute_reduction=None,
    attribute_fill=None,
    fraction=False,
    distance=False,
    band=None,
):
    """Voxelize a mesh into a ``pyvista.ImageData``.

    Parameters
    ----------
    mesh : pyvista.DataSet or MultiBlock, vtkDataObject, str or os.PathLike
        The mesh: a dataset of any type (its outer surface, triangulated), a MultiBlock
        (its blocks appended) or a mesh file (.stl, .obj, .ply, .vtp, .off).
    dims : int or sequence of 3 ints, optional
        Voxels along x, y, z. Default: 256 along the longest side, cubic voxels.
    spacing : float or sequence of 3 floats, optional
        The voxel size instead of ``dims``: the grid is centred on the mesh (or
        ``bounds``) and ``padding`` voxels larger on each side.
    mode : {'auto', 'solid', 'surface', 'conservative'}, optional
        Default auto: solid for a closed mesh; a winding solid for an open mesh that
        encloses a volume (holes, cracks, soups); conservative for a sheet, as everywhere.
    fill : {'nonzero', 'parity', 'winding'}, optional
        The solid fill rule: winding number not 0 (the union of overlapping closed parts;
        default for a closed mesh), odd crossings, or generalized winding number above 1/2
        (Jacobson et al. 2013: holes, cracks, soups; nonzero on closed meshes; default open).
    backend : {'auto', 'gpu', 'exact'}
        auto: gpu on a hardware OpenGL renderer, exact (CGAL) on a software one.
    bounds : sequence of 6 floats, optional
        (xmin, xmax, ymin, ymax, zmin, zmax) of the grid; default the mesh's, grown.
    padding, progress_bar : float, bool
        Voxels added on each side of the mesh's bounds (without ``bounds``); a progress
        bar on stderr (when it is a terminal).
    labels, label_array, overlap : optional
        A label volume ("Labels", the label table in ``field_data``): labels True or
        'blocks' (a MultiBlock's), 'array' (the integer cell array ``label_array``) or
        'component'; overlap 'last' (default), 'first', 'smallest' or 'priority=L1,L2,...'.
    attributes, attribute_reduction, attribute_fill : optional
        Point or cell arrays carried onto the voxels the surface touches:
        names, 'mean', 'max', 'min' or 'area', the value elsewhere (0).
    fraction, distance, band : optional
        Also the float32 arrays "VolumeFraction" (the exact fraction of each voxel's box
        inside the solid; closed meshes; with labels inside the voxel's own label's part,
        where "Labels" is 0 inside the whole input) and "SignedDistance" (world units,
        negative where Occupancy is 1; exact within ``band`` voxels, default 3, or 'all';
        a solid mode).

    Returns
    -------
    pyvista.ImageData: a point a voxel (its centre), uint8 "Occupancy" and the arrays asked for.

    Raises TypeError, ValueError (a bad argument, before any work), FileNotFoundError,
    RuntimeError (the voxelizer's error).

    Examples: the module's.
    """
    arguments = _voxelize_arguments(
        mesh, dims, spacing, mode, fill, backend, bounds, padding, progress_bar
    )
    voxelizer = simple.Voxelize(**arguments, **_label_arguments(labels, label_array, overlap))
    names = ("attributes", "attribute_reduction", "attribute_fill")
    set_attributes(voxelizer, attributes, attribute_reduction, attribute_fill, names)
    set_fraction(voxelizer, fraction, "fraction")
    set_distance(voxelizer, distance, band, ("distance", "band"))
    if progress_bar:
        Progress("voxelize", True).attach(voxelizer)
    image = update(voxelizer, prefix="voxelize: ", scalars=True)
    return pv.wrap(image)


def volume(mesh, dims=None, fill=None, backend="auto", allow_open=False):
    """The volume a mesh encloses, as ``slicemap volume`` computes it.

    Counts the solid voxels of a uniform grid; the voxels no triangle touches
    bracket the true volume (guaranteed for closed meshes). An open mesh gets
    its winding solid's volume, "guaranteed" False.

    Parameters
    ----------
    mesh : pyvista.DataSet, vtkDataSet, str or os.PathLike
        As for ``voxelize``.
    dims : int or sequence of 3 ints, optional
        Default: 256 along the longest side.
    fill : {'winding', 'nonzero', 'parity'}, optional
        Default winding (on a closed mesh the nonzero rule, bit for bit).
    backend : {'auto', 'gpu', 'exact'}
    allow_open : bool
        With fill 'nonzero' or 'parity', estimate an open mesh too (its
        bracket is then not guaranteed); refused otherwise. The winding
        rule takes open meshes without it.

    Returns
    -------
    dict
        "volume" (the estimate), "error_bound", "lower", "upper",
        "guaranteed", "open_edges", "boundary_loops", "fill", "dims",
        "bounds", ... as the command
        line's --stats.

    Examples
    --------
    >>> import pyvista as pv
    >>> from slicemap.pyvista import volume
    >>> result = volume(pv.Cube(x_length=2.0, y_length=1.0, z_length=1.0), dims=64)
    >>> result["lower"] <= 2.0 <= result["upper"]
    True
    """
    surface = _surface(mesh)
    if isinstance(surface, vtkCompositeDataSet):
        raise TypeError("volume takes one mesh, not a composite dataset")
    dims = None if dims is None else _positive(dims, "dims", numbers.Integral)
    fill = None if fill is None else check_choice(fill, FILLS, "fill")
    check_choice(backend, BACKENDS, "backend")
    if not isinstance(allow_open, bool):
        raise TypeError(f"allow_open must be True or False, not {allow_open!r}")
    return estimate_volume(surface, dims, backend.lower(), fill=fill, allow_open=allow_open)
