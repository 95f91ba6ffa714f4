# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Slicemap: GPU scene voxelization with slicemaps, as VTK filters.

Filters (VTK-wrapped C++):

- ``vtkSlicemapVoxelizer``: GPU voxelizer (surface OR / solid XOR slicemaps).
- ``vtkSlicemapExactVoxelizer``: exact CGAL reference on the same grid.
- ``vtkSlicemapAutoVoxelizer``: either of the two, chosen by ``SetBackend``
  (auto: exact on a software OpenGL renderer such as llvmpipe, GPU otherwise).
- ``vtkSlicemapVoxelizerBase``: the filter itself, over any backend object
  (``SetSlicemapBackend``): ``vtkSlicemapGPUBackend`` or
  ``vtkSlicemapExactBackend``, the two filters above use (abstract:
  ``vtkSlicemapBackend``).
- ``vtkSlicemapSelfIntersections``: counts intersecting triangle pairs (CGAL).
- ``vtkSlicemapOFFReader``: reader for CGAL's .off meshes.
- ``vtkSlicemapOpenVDBWriter`` / ``vtkSlicemapOpenVDBReader``: volumes as
  sparse OpenVDB grids (.vdb).

Pure Python: ``slicemap.simple`` (ParaView-style functions such as
``Voxelize(Input=..., Dimensions=[...], Mode='Solid')``), ``slicemap.arrays``
(numpy views without copies), ``slicemap.formats`` (.vti, .vdb, .npy, .raw
volumes by extension), ``slicemap.cli`` (the ``slicemap`` command),
``slicemap.pipeline`` (mode and grid names mapped to the filters' constants;
``update``, which raises the filters' errors as exceptions),
``slicemap.volume`` (a closed mesh's volume with a guaranteed bracket),
``slicemap.progress`` (a progress bar) and ``slicemap.scenes`` (``read_mesh``,
the checked mesh reader).

Render passes (set on a vtkRenderer): ``vtkSlicemapTransmittancePass``
(transmittance shadows), ``vtkSlicemapRefractionPass`` (refraction and
absorption of closed actors), ``vtkSlicemapShadowVolumePass`` (stencil shadow
volumes, culled and clamped with the receivers' slicemap); demo scenes in
``slicemap.effects`` and ``slicemap.forest``.

Without a usable X display, importing slicemap installs
``vtkSlicemapHeadlessFactory``: ``vtk.vtkRenderWindow()`` then gives a
``vtkSlicemapEGLRenderWindow`` (surfaceless EGL, offscreen) instead of an X
window that would abort the process (``vtkSlicemapHeadlessFactory.Uninstall()``
undoes it).

Example
-------
>>> import vtk, slicemap
>>> sphere = vtk.vtkSphereSource()
>>> vox = slicemap.vtkSlicemapVoxelizer()
>>> vox.SetInputConnection(sphere.GetOutputPort())
>>> vox.SetDimensions(64, 64, 64)
>>> vox.SetModeToSolid()
>>> vox.Update()
>>> vox.GetOutput().GetPointData().GetArray("Occupancy").GetName()
'Occupancy'

The adaptive (deformed) grid spreads each column's slices between its near and
far surface depth; output 2 is a vtkStructuredGrid at the true depths, and
``slicemap.volume.adaptive_volume`` turns a solid one into a volume:

>>> vox.SetGridTypeToAdaptive()
>>> vox.Update()
>>> vox.GetAdaptiveOutput().GetNumberOfPoints()
262144
>>> from slicemap.volume import adaptive_volume
>>> round(adaptive_volume(vox), 2)  # the source's 8 x 8 polyhedron, not 4/3 pi 0.5^3
0.45
"""

# The GL implementation and the modules our classes derive from must be
# loaded first, as `import vtk` does.
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkIOCore  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

from .vtkFiltersSlicemap import vtkSlicemapGPUBackend, vtkSlicemapVoxelizer  # noqa: F401
from .vtkFiltersSlicemapAuto import vtkSlicemapAutoVoxelizer  # noqa: F401
from .vtkFiltersSlicemapCore import vtkSlicemapBackend, vtkSlicemapVoxelizerBase  # noqa: F401
from .vtkFiltersSlicemapExact import (  # noqa: F401
    vtkSlicemapExactBackend,
    vtkSlicemapExactVoxelizer,
    vtkSlicemapSelfIntersections,  # noqa: F401
)
from .vtkIOSlicemapGeometry import vtkSlicemapOFFReader  # noqa: F401
from .vtkIOSlicemapOpenVDB import vtkSlicemapOpenVDBReader, vtkSlicemapOpenVDBWriter  # noqa: F401
from .vtkRenderingSlicemap import (  # noqa: F401
    vtkSlicemapRefractionPass,
    vtkSlicemapShadowVolumePass,
    vtkSlicemapTransmittancePass,
)
from .vtkRenderingSlicemapCore import (  # noqa: F401
    vtkSlicemapEGLRenderWindow,
    vtkSlicemapGPUVoxelizer,
    vtkSlicemapHeadlessFactory,
    vtkSlicemapOffscreenWindow,
)

__all__ = [
    "vtkSlicemapEGLRenderWindow",
    "vtkSlicemapGPUVoxelizer",
    "vtkSlicemapHeadlessFactory",
    "vtkSlicemapOffscreenWindow",
    "vtkSlicemapRefractionPass",
    "vtkSlicemapShadowVolumePass",
    "vtkSlicemapTransmittancePass",
    "vtkSlicemapAutoVoxelizer",
    "vtkSlicemapBackend",
    "vtkSlicemapExactBackend",
    "vtkSlicemapExactVoxelizer",
    "vtkSlicemapGPUBackend",
    "vtkSlicemapSelfIntersections",
    "vtkSlicemapVoxelizer",
    "vtkSlicemapVoxelizerBase",
    "vtkSlicemapOFFReader",
    "vtkSlicemapOpenVDBReader",
    "vtkSlicemapOpenVDBWriter",
]

# Without a display, vtkRenderWindow() is an EGL window rather than an X one
# that aborts the process on its first render.
vtkSlicemapHeadlessFactory.InstallIfNoDisplay()
