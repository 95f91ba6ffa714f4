# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""numpy access to Slicemap's volumes, without copies.

A volume's point array becomes a numpy view of shape ``(nx, ny, nz)``
(``(nx, ny, nz, components)`` for several components) indexed
``[i, j, k]`` like the grid, in Fortran order because VTK stores x fastest;
writing through the view changes the VTK array. Outputs are plain
``vtkImageData``, which ``pyvista.wrap`` accepts as a ``pyvista.ImageData``
(``UniformGrid`` in older releases).
"""

import numpy
from vtkmodules.util import numpy_support


def volume_array(image, name=None):
    """The point array `name` of `image` (default: the active scalars) as a
    numpy view of shape (nx, ny, nz), shared with VTK (no copy).

    Parameters
    ----------
    image : vtkImageData
        A volume, e.g. ``vtkSlicemapVoxelizer().GetOutput()``.
    name : str, optional
        The point array; by default the active scalars ("Occupancy").

    Raises
    ------
    KeyError
        The image has no such point array (or no scalars).

    Examples
    --------
    >>> import vtk, slicemap
    >>> from slicemap.arrays import volume_array
    >>> vox = slicemap.vtkSlicemapVoxelizer()
    >>> sphere = vtk.vtkSphereSource()   # keep the source referenced
    >>> vox.SetInputConnection(sphere.GetOutputPort())
    >>> vox.SetDimensions(24, 20, 16)
    >>> vox.SetModeToSolid()
    >>> vox.Update()
    >>> occupancy = volume_array(vox.GetOutput())
    >>> occupancy.shape, occupancy.dtype.name
    ((24, 20, 16), 'uint8')
    >>> int(occupancy.sum()) == vox.GetNumberOfOccupiedVoxels()
    True
    >>> int(occupancy[12, 10, 8])    # the center voxel is inside
    1
    """
    data = image.GetPointData()
    array = data.GetScalars() if name is None else data.GetArray(name)
    if array is None:
        raise KeyError(
            f"the image has no point array {name!r}" if name else "the image has no point scalars"
        )
    dims = image.GetDimensions()
    view = numpy_support.vtk_to_numpy(array)
    components = array.GetNumberOfComponents()
    if components == 1:
        return view.reshape(dims, order="F")
    # (n, c) C-ordered: point index x fastest, component fastest of all.
    return view.reshape((dims[2], dims[1], dims[0], components)).transpose(2, 1, 0, 3)


def image_from_array(array, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0), name="Occupancy"):
    """A vtkImageData whose point scalars are `array` (shape (nx, ny, nz)),
    shared without a copy when `array` is Fortran-contiguous (as
    volume_array's views and numpy.load of our .npy files are); other
    layouts are copied once into Fortran order.

    The image keeps `array` alive. `origin` is the center of voxel (0, 0, 0).

    Examples
    --------
    >>> import numpy
    >>> from slicemap.arrays import image_from_array, volume_array
    >>> ball = numpy.zeros((8, 8, 8), dtype=numpy.uint8, order="F")
    >>> ball[2:6, 2:6, 2:6] = 1
    >>> image = image_from_array(ball, spacing=(0.5, 0.5, 0.5))
    >>> image.GetDimensions(), image.GetPointData().GetScalars().GetName()
    ((8, 8, 8), 'Occupancy')
    >>> numpy.shares_memory(volume_array(image), ball)
    True
    """
    from vtkmodules.vtkCommonDataModel import vtkImageData

    array = numpy.asarray(array)
    if array.ndim != 3:
        raise ValueError(f"a volume array needs 3 dimensions (nx, ny, nz), got shape {array.shape}")
    if array.dtype == numpy.bool_:
        array = array.astype(numpy.uint8, order="F")
    flat = numpy.asfortranarray(array).ravel(order="K")
    vtk_array = numpy_support.numpy_to_vtk(flat, deep=False)
    vtk_array._numpy_reference = flat  # keep the memory alive with the array
    vtk_array.SetName(name)
    image = vtkImageData()
    image.SetDimensions(*array.shape)
    image.SetSpacing(*spacing)
    image.SetOrigin(*origin)
    image.GetPointData().SetScalars(vtk_array)
    return image
