# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Slicemap's classes for ParaView's Python (pvpython, pvbatch): the modules
the Slicemap plugin is built from, wrapped against ParaView's own VTK.

The render passes are set on a vtkRenderer of ParaView's VTK, as in the VTK
build's ``slicemap`` package::

    from slicemap_paraview import vtkSlicemapTransmittancePass
    renderer.SetPass(vtkSlicemapTransmittancePass())

The filters are here too (``vtkSlicemapAutoVoxelizer`` and the backends); in
a pipeline of proxies use the plugin's filters instead (``LoadPlugin``, then
``Voxelize``).
"""

# The GL implementation and the modules our classes derive from must be
# loaded first, as `import vtk` does; then ours, in the order they depend on
# each other.
# isort: off
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkIOCore  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

from .vtkRenderingSlicemapCore import (  # noqa: F401
    vtkSlicemapGPUVoxelizer,
    vtkSlicemapOffscreenWindow,
)
from .vtkRenderingSlicemap import (  # noqa: F401
    vtkSlicemapRefractionPass,
    vtkSlicemapShadowVolumePass,
    vtkSlicemapTransmittancePass,
)
from .vtkFiltersSlicemapCore import vtkSlicemapVoxelizerBase  # noqa: F401
from .vtkFiltersSlicemap import vtkSlicemapVoxelizer  # noqa: F401
from .vtkFiltersSlicemapExact import vtkSlicemapExactVoxelizer  # noqa: F401
from .vtkFiltersSlicemapAuto import vtkSlicemapAutoVoxelizer  # noqa: F401
from .vtkIOSlicemapGeometry import vtkSlicemapOFFReader  # noqa: F401
from .vtkIOSlicemapOpenVDB import vtkSlicemapOpenVDBReader, vtkSlicemapOpenVDBWriter  # noqa: F401
# isort: on

__all__ = [
    "vtkSlicemapAutoVoxelizer",
    "vtkSlicemapExactVoxelizer",
    "vtkSlicemapGPUVoxelizer",
    "vtkSlicemapOFFReader",
    "vtkSlicemapOffscreenWindow",
    "vtkSlicemapOpenVDBReader",
    "vtkSlicemapOpenVDBWriter",
    "vtkSlicemapRefractionPass",
    "vtkSlicemapShadowVolumePass",
    "vtkSlicemapTransmittancePass",
    "vtkSlicemapVoxelizer",
    "vtkSlicemapVoxelizerBase",
]
