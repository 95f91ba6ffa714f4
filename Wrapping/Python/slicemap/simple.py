# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""ParaView-style scripting: functions that build VTK pipelines.

As in ``paraview.simple``, each function takes keyword arguments named like
the filter's properties, returns a pipeline object (here a plain VTK
algorithm, not yet updated) and makes it the *active source*, which is the
default ``Input`` of the next function. ``Input`` may be a VTK algorithm, an
output port, a data object, or a file name. Arguments are checked, and a
typed error (``TypeError``, ``ValueError``, ``FileNotFoundError``) raised,
before any work starts; pipeline errors raise ``RuntimeError`` with VTK's
message. The returned objects keep their inputs alive, so chained calls are
safe to write inline.

Examples
--------
Voxelize a mesh, fetch the volume, save it as OpenVDB:

>>> import os, tempfile
>>> from slicemap.simple import Sphere, Voxelize, Fetch, SaveData
>>> ball = Sphere(Radius=1.0, Resolution=48)
>>> volume = Voxelize(Input=ball, Dimensions=[32, 32, 32], Mode='Solid')
>>> image = Fetch(volume)                      # updates; a vtkImageData
>>> image.GetDimensions()
(32, 32, 32)
>>> volume.GetNumberOfOccupiedVoxels() > 0.45 * 32 ** 3 * 3.14159 / 6
True
>>> path = os.path.join(tempfile.mkdtemp(), 'ball.vdb')
>>> SaveData(path, Input=volume, GridType='Fog')

The GPU and the exact backend give the same voxels (ties apart):

>>> gpu = Voxelize(Input=Sphere(Radius=1.0), Dimensions=[24, 24, 24], Mode='Solid',
...                Backend='GPU')
>>> exact = Voxelize(Input=gpu.GetInputAlgorithm(), Dimensions=[24, 24, 24],
...                  Mode='Solid', Backend='Exact')
>>> _ = Fetch(gpu), Fetch(exact)
>>> gpu.GetNumberOfOccupiedVoxels() == exact.GetNumberOfOccupiedVoxels()
True

The active source threads through a script:

>>> Sphere(Radius=0.5)                             # doctest: +ELLIPSIS
<...vtkTrivialProducer...>
>>> surface = Voxelize(Dimensions=[16, 16, 16])    # Input: the sphere above
>>> GetActiveSource() is surface
True
>>> from slicemap.arrays import volume_array
>>> volume_array(Fetch()).shape
(16, 16, 16)
"""

import numbers
import os

from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkImageData, vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm, vtkAlgorithmOutput, vtkTrivialProducer

from . import formats
from .pipeline import (
    AXES,
    BACKENDS,
    FILLS,
    GRIDS,
    MODES,
    check_bounds,
    check_choice,
    create_voxelizer,
    label_options,
    set_attributes,
    set_distance,
    set_fraction,
    set_labels,
    update,
)
from .scenes import READERS, MeshReader, default_scene

VOLUME_READERS = (".vti", ".vdb")

_active = None


def GetActiveSource():
    """The pipeline object made or set last (None at first)."""
    return _active


def SetActiveSource(source):
    """Make `source` (a VTK algorithm, or None) the default Input."""
    global _active
    if source is not None and not isinstance(source, vtkAlgorithm):
        raise TypeError(f"an active source is a VTK algorithm, not {type(source).__name__}")
    _active = source


def _activate(algorithm):
    SetActiveSource(algorithm)
    return algorithm


def _producer(data):
    producer = vtkTrivialProducer()
    producer.SetOutput(data)
    producer._slicemap_data = data
    return producer


def _input(Input, what):
    """(algorithm output port, object to keep alive) for an Input argument."""
    if Input is None:
        Input = _active
        if Input is None:
            raise ValueError(f"{what}: no Input given and no active source")
    if isinstance(Input, (str, os.PathLike)):
        Input = OpenDataFile(os.fspath(Input))
    if isinstance(Input, vtkAlgorithm):
        if Input.GetNumberOfOutputPorts() < 1:
            raise TypeError(f"{what}: Input {Input.GetClassName()} has no output")
        return Input.GetOutputPort(), Input
    if isinstance(Input, vtkAlgorithmOutput):
        return Input, Input
    if isinstance(Input, vtkDataObject):
        producer = _producer(Input)
        return producer.GetOutputPort(), producer
    raise TypeError(
        f"{what}: Input must be a VTK algorithm, output port, data object or "
        f"file name, not {type(Input).__name__}"
    )


def _triple(value, name, kind, positive):
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be a sequence of 3 numbers, not a string ({value!r})")
    try:
        items = list(value)
    except TypeError:
        raise TypeError(
            f"{name} must be a sequence of 3 numbers, not {type(value).__name__}"
        ) from None
    if len(items) != 3:
        raise ValueError(f"{name} must have 3 values, not {len(items)}")
    out = []
    for item in items:
        if isinstance(item, (str, bytes, bool)) or not isinstance(item, numbers.Real):
            raise TypeError(f"{name} values must be numbers, not {item!r}")
        if kind is int and not float(item).is_integer():
            raise TypeError(f"{name} values must be integers, not {item!r}")
        number = kind(item)
        if positive and not number > 0:
            raise ValueError(f"{name} values must be positive, not {item!r}")
        out.append(number)
    return out


def OpenDataFile(FileName):
    """A reader for a mesh (.stl, .obj, .ply, .vtp, .off, .vtk, .vtu, .vtm, .glb, .gltf)
    or volume (.vti, .vdb) file.

    Raises FileNotFoundError or ValueError (unknown extension) at once; read
    errors surface as RuntimeError when the pipeline updates (Fetch). Meshes
    are read by slicemap.scenes.read_mesh (a MeshReader), which checks the
    file's structure before VTK's reader sees it.
    """
    path = os.fspath(FileName)
    ext = os.path.splitext(path)[1].lower()
    if ext in READERS:
        reader = MeshReader()
    elif ext == ".vti":
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader

        reader = vtkXMLImageDataReader()
    elif ext == ".vdb":
        from .vtkIOSlicemapOpenVDB import vtkSlicemapOpenVDBReader

        reader = vtkSlicemapOpenVDBReader()
    else:
        raise ValueError(
            f"{path}: unsupported extension {ext or '(none)'!r}; use one of "
            + ", ".join(sorted(list(READERS) + list(VOLUME_READERS)))
        )
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path}: no such file")
    reader.SetFileName(path)
    return _activate(reader)


def Sphere(Radius=0.5, Center=(0.0, 0.0, 0.0), Resolution=32):
    """A closed triangulated sphere (vtkSphereSource) as a source."""
    from vtkmodules.vtkFiltersSources import vtkSphereSource

    if not float(Radius) > 0:
        raise ValueError(f"Radius must be positive, not {Radius!r}")
    center = _triple(Center, "Center", float, False)
    if isinstance(Resolution, bool) or int(Resolution) != Resolution or Resolution < 3:
        raise ValueError(f"Resolution must be an integer of at least 3, not {Resolution!r}")
    source = vtkSphereSource()
    source.SetRadius(float(Radius))
    source.SetCenter(*center)
    source.SetThetaResolution(int(Resolution))
    source.SetPhiResolution(int(Resolution))
    source.Update()
    mesh = vtkPolyData()
    mesh.ShallowCopy(source.GetOutput())
    return _activate(_producer(mesh))


def DefaultScene():
    """The built-in scene (a torus, a sphere and a box; closed) as a source."""
    return _activate(_producer(default_scene()))


def Voxelize(
    Input=None,
    Dimensions=None,
    ModelBounds=None,
    Mode=None,
    SlicingAxis="Z",
    Backend="Auto",
    GeneratePackedSlicemap=False,
    GridType="Uniform",
    FuseAxes=False,
    BoundsPadding=1.0,
    FillRule=None,
    LongestDimension=None,
    Labels=None,
    LabelArray=None,
    Overlap=None,
    Attributes=None,
    AttributeReduction=None,
    AttributeFill=None,
    VolumeFraction=False,
    SignedDistance=False,
    DistanceBand=None,
):
    """Voxelize a mesh: a vtkSlicemapAutoVoxelizer (slicemap.pipeline.create_voxelizer)
    connected to Input, not yet updated, whose Backend is 'GPU', 'Exact' or 'Auto' (the
    default: it picks one at each update). Dimensions, Mode, FillRule and LongestDimension
    left out keep the voxelizer's defaults: 256 along the longest side, Auto, NonZero.

    Parameters
    ----------
    Input : algorithm, output port, vtkPolyData, composite dataset or file name, optional
        The mesh (a composite's leaves appended); default the active source.
    Dimensions, ModelBounds, LongestDimension : 3 positive ints, 6 floats, int, optional
        Voxels along x, y, z (default LongestDimension, 256, along the longest side, cubic
        voxels); (xmin, xmax, ymin, ymax, zmin, zmax) (default the input's, grown a voxel).
    Mode : 'Auto', 'Surface', 'Solid' or 'Conservative', optional
        Default Auto: Solid for a closed mesh, Solid with FillRule Winding for an open one
        that encloses a volume (Conservative under 'Parity') and Conservative for a sheet.
    SlicingAxis, Backend : 'X', 'Y' or 'Z'; 'Auto', 'GPU' or 'Exact'
        Backend Auto: GPU on a hardware OpenGL renderer, Exact (faster) on a software one.
    GeneratePackedSlicemap, GridType, FuseAxes, BoundsPadding : optional
        The packed slicemap on output port 1; 'Uniform' or 'Adaptive' (each column's slices
        between its near and far depth, output 2); x, y and z combined (OR; a 2-of-3 vote
        for solid); the voxels added on each side of the input's bounds (no ModelBounds).
    FillRule : 'NonZero', 'Parity' or 'Winding', optional
        Which centres a solid fills: winding number not 0 (the union of overlapping
        parts; default), odd crossings below (the paper's XOR), or generalized winding
        number above 1/2 (meshes with holes, cracks and soups; NonZero on closed meshes).
    Labels, LabelArray, Overlap : optional
        "Labels" scalars (the table in field data) by 'blocks' (a composite's leaves),
        'array' (the integer cell array LabelArray) or 'component'; Overlap 'last'
        (default), 'first', 'smallest' or 'priority=L1,L2,...' (highest first).
    Attributes, AttributeReduction, AttributeFill : optional
        Arrays carried onto the voxels the surface touches: names, 'Mean', 'Max', 'Min'
        or 'Area', the value elsewhere (0).
    VolumeFraction, SignedDistance, DistanceBand : optional
        Also the float arrays "VolumeFraction" (the exact fraction of each voxel's box inside
        the solid; closed meshes; with Labels inside the voxel's own label's part, where
        "Labels" is 0 inside the whole input) and "SignedDistance" (world units, negative
        where Occupancy is set; exact within DistanceBand voxels, default 3, or 'all').

    Returns
    -------
    vtkSlicemapVoxelizerBase: output 0 with "Occupancy" point scalars and the arrays asked
    for; GetNumberOfOccupiedVoxels(), GetFractionVolume(), GetStageSeconds(name).

    Examples: the module's (the backends agree).
    """
    mode, fill, axis, backend = _check_method(Mode, FillRule, SlicingAxis, Backend)
    dims, bounds, options = _check_grid(
        Dimensions, LongestDimension, ModelBounds, GridType, FuseAxes, BoundsPadding
    )
    labels = label_options(Labels, LabelArray, Overlap)  # checked before any work
    port, keep = _input(Input, "Voxelize")
    filt = set_labels(create_voxelizer(backend, dims, mode, fill, bounds), *labels)
    set_attributes(filt, Attributes, AttributeReduction, AttributeFill)
    set_fraction(filt, VolumeFraction)
    set_distance(filt, SignedDistance, DistanceBand)
    filt.SetInputConnection(port)
    filt._slicemap_input = keep
    return _activate(_set_options(filt, axis, GeneratePackedSlicemap, *options))


def _check_method(Mode, FillRule, SlicingAxis, Backend):
    """Voxelize's Mode, FillRule, SlicingAxis and Backend checked (ValueError
    naming the argument otherwise): (mode, fill, axis, backend) in lower
    case, mode and fill None where left out."""
    mode = None if Mode is None else check_choice(Mode, MODES, "Mode")
    fill = None if FillRule is None else check_choice(FillRule, FILLS, "FillRule")
    axis = check_choice(SlicingAxis, AXES, "SlicingAxis")
    return mode, fill, axis, check_choice(Backend, BACKENDS, "Backend")


def _check_grid(Dimensions, LongestDimension, ModelBounds, GridType, FuseAxes, BoundsPadding):
    """Voxelize's grid arguments checked (TypeError or ValueError naming the
    argument otherwise): dims and bounds (None where left out) and the
    (LongestDimension, grid type, FuseAxes, BoundsPadding) of _set_options."""
    dims = None if Dimensions is None else _triple(Dimensions, "Dimensions", int, True)
    if LongestDimension is not None and (
        isinstance(LongestDimension, bool)
        or not isinstance(LongestDimension, numbers.Integral)
        or not LongestDimension > 0
    ):
        raise ValueError(f"LongestDimension must be a positive integer, not {LongestDimension!r}")
    bounds = check_bounds(ModelBounds, "ModelBounds")
    grid = check_choice(GridType, GRIDS, "GridType")
    if not isinstance(FuseAxes, (bool, int)):
        raise TypeError(f"FuseAxes must be True or False, not {FuseAxes!r}")
    if isinstance(BoundsPadding, bool) or not isinstance(BoundsPadding, numbers.Real):
        raise TypeError(f"BoundsPadding must be a number of voxels, not {BoundsPadding!r}")
    if not BoundsPadding >= 0:
        raise ValueError(f"BoundsPadding must be >= 0, not {BoundsPadding!r}")
    return dims, bounds, (LongestDimension, grid, FuseAxes, BoundsPadding)


def _set_options(filt, axis, packed, longest, grid, fuse, padding):
    """Set Voxelize's checked settings beyond create_voxelizer's on `filt`; returns it."""
    if longest is not None:
        filt.SetLongestDimension(int(longest))
    filt.SetSlicingAxis(AXES[axis])
    filt.SetGeneratePackedSlicemap(bool(packed))
    filt.SetGridType(GRIDS[grid])
    filt.SetFuseAxes(bool(fuse))
    filt.SetBoundsPadding(float(padding))
    return filt


def Fetch(Input=None, OutputPort=0):
    """Update Input (default the active source) and return its output data object.

    Raises RuntimeError with VTK's message when the pipeline reports an error.
    """
    port, keep = _input(Input, "Fetch")
    algorithm = port.GetProducer()
    return update(algorithm, port.GetIndex() if OutputPort == 0 else OutputPort, name=True)


def SaveData(FileName, Input=None, GridType="Bool"):
    """Update Input (default the active source) and write its volume to
    FileName by extension: .vti, .vdb (GridType 'Bool' or 'Fog'), .npy, .raw
    (+ FileName.json), .nii, .nii.gz, .mha or .mhd. See slicemap.formats.
    """
    grid = check_choice(GridType, ("bool", "fog"), "GridType")
    try:
        formats.extension(os.fspath(FileName))
    except formats.FormatError as error:
        raise ValueError(str(error)) from error
    data = Fetch(Input)
    if not isinstance(data, vtkImageData):
        raise TypeError(f"SaveData writes volumes (vtkImageData), not {data.GetClassName()}")
    formats.write_volume(data, os.fspath(FileName), grid_type=grid)


def SaveScreenshot(FileName, Input=None, ImageResolution=(800, 600)):
    """Render the volume of Input (its "Occupancy" contoured at 0.5) to a PNG."""
    from .picture import render_volume

    data = Fetch(Input)
    if not isinstance(data, vtkImageData):
        raise TypeError(f"SaveScreenshot renders volumes (vtkImageData), not {data.GetClassName()}")
    render_volume(data, os.fspath(FileName), size=tuple(int(v) for v in ImageResolution))


__all__ = [
    "GetActiveSource",
    "SetActiveSource",
    "OpenDataFile",
    "Sphere",
    "DefaultScene",
    "Voxelize",
    "Fetch",
    "SaveData",
    "SaveScreenshot",
]
