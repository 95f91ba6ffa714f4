# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Mesh input for Slicemap: readers by file extension and the built-in scene."""

import os

from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkCleanPolyData, vtkTriangleFilter
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkParametricFunctionSource, vtkSphereSource
from vtkmodules.vtkIOGeometry import vtkGLTFReader, vtkOBJReader, vtkSTLReader
from vtkmodules.vtkIOLegacy import vtkGenericDataObjectReader
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import (
    vtkXMLMultiBlockDataReader,
    vtkXMLPolyDataReader,
    vtkXMLUnstructuredGridReader,
)

from .meshcheck import MeshCheckError, check_file
from .pipeline import CapturedMessages, update
from .vtkIOSlicemapGeometry import vtkSlicemapOFFReader

READERS = {
    ".stl": vtkSTLReader,
    ".obj": vtkOBJReader,
    ".ply": vtkPLYReader,
    ".vtp": vtkXMLPolyDataReader,
    ".off": vtkSlicemapOFFReader,
    ".vtk": vtkGenericDataObjectReader,  # legacy VTK: any dataset, or multiblock
    ".vtu": vtkXMLUnstructuredGridReader,
    ".vtm": vtkXMLMultiBlockDataReader,
    ".glb": vtkGLTFReader,
    ".gltf": vtkGLTFReader,
}
# Formats whose datasets are voxelized by their outer surface, and whose
# readers report some failures only as messages of readers inside them (a
# .vtm's pieces) or as warnings (a truncated legacy .vtk: "Error reading
# binary data!", with the cells read so far returned).
DATASET_FORMATS = (".vtk", ".vtu", ".vtm", ".glb", ".gltf")


class MeshError(ValueError):
    """The input mesh cannot be read."""


def outer_surface(data):
    """`data` as one vtkPolyData: polydata as they are, other datasets (an
    unstructured grid, an image) by their outer surface (vtkDataSetSurfaceFilter,
    triangulated), a composite dataset's leaves all appended."""
    if data.IsA("vtkPolyData"):
        return data
    leaves = [leaf for leaf, _ in _leaves(data)]
    parts = vtkAppendPolyData()
    for leaf in leaves:
        if leaf.IsA("vtkPolyData"):
            parts.AddInputData(leaf)
        elif leaf.IsA("vtkDataSet"):
            surface = vtkDataSetSurfaceFilter()
            surface.SetInputData(leaf)
            triangles = vtkTriangleFilter()
            triangles.SetInputConnection(surface.GetOutputPort())
            triangles.Update()
            parts.AddInputData(triangles.GetOutput())
    mesh = vtkPolyData()
    if parts.GetNumberOfInputConnections(0):
        parts.Update()
        mesh.ShallowCopy(parts.GetOutput())
    return mesh


def _read_dataset(reader, prefix):
    """Run a DATASET_FORMATS reader; its errors, and those of the readers it
    makes, raise MeshError (a legacy reader's warnings too: they mean data
    missing)."""
    legacy = reader.IsA("vtkDataReader")
    with CapturedMessages() as captured:
        output = update(reader, error=MeshError, prefix=prefix, fallback="read error")
    problems = captured.errors + (captured.warnings if legacy else [])
    if problems:
        raise MeshError(prefix + problems[0])
    return output


def _leaves(data):
    """The leaves of a composite dataset in traversal order, each with its
    block name (None where it has none); `data` itself when not composite."""
    if not data.IsA("vtkCompositeDataSet"):
        return [(data, None)]
    from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet

    leaves = []
    iterator = data.NewIterator()
    iterator.InitTraversal()
    while not iterator.IsDoneWithTraversal():
        meta = iterator.GetCurrentMetaData() if iterator.HasCurrentMetaData() else None
        name = meta.Get(vtkCompositeDataSet.NAME()) if meta is not None else None
        leaves.append((iterator.GetCurrentDataObject(), name))
        iterator.GoToNextItem()
    return leaves


def read_mesh(path):
    """Read a mesh into vtkPolyData: a surface (.stl, .obj, .ply, .vtp, .off,
    .glb, .gltf) or any VTK dataset by its outer surface (legacy .vtk, .vtu,
    .vtm with all its leaf blocks).

    Raises MeshError naming the file and the problem: missing, empty,
    truncated or garbage files, missing pieces or buffers, and files without
    polygons.
    """
    mesh = outer_surface(_read_file(path))
    _require_polygons(path, mesh)
    return mesh


def read_parts(path, name=None):
    """Read a mesh file as a vtkMultiBlockDataSet of parts, a leaf for each
    leaf block of a .vtm, legacy multiblock .vtk or glTF file (its outer
    surface, as read_mesh takes it; named as a label by block names it,
    vtkSlicemapVoxelizerBase.GetLeafNames: its block name, else its named
    ancestors' such as a glTF node's), one leaf, named `name`, for any other
    file: the input of a label volume by block. Raises MeshError as read_mesh
    does."""
    from vtkmodules.vtkCommonCore import vtkStringArray
    from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet, vtkMultiBlockDataSet

    from .vtkFiltersSlicemapCore import vtkSlicemapVoxelizerBase

    data = _read_file(path)
    parts = vtkMultiBlockDataSet()
    leaves = _leaves(data)
    names = vtkStringArray()
    vtkSlicemapVoxelizerBase.GetLeafNames(data, names)
    for index, (leaf, _) in enumerate(leaves):
        parts.SetBlock(index, outer_surface(leaf))
        own = names.GetValue(index)
        if own or (name and len(leaves) == 1):
            parts.GetMetaData(index).Set(vtkCompositeDataSet.NAME(), own or name)
    _require_polygons(path, outer_surface(parts))
    return parts


def _require_polygons(path, mesh):
    """MeshError unless `mesh` (read from `path`) has something to voxelize."""
    if mesh.GetNumberOfPolys() + mesh.GetNumberOfStrips() == 0:
        raise MeshError(
            f"{path}: no polygons or triangle strips to voxelize ({mesh.GetNumberOfPoints()} "
            f"points, {mesh.GetNumberOfLines()} lines, {mesh.GetNumberOfVerts()} vertices)"
        )


def _read_file(path):
    """The data object a mesh file's reader gives (checked first: meshcheck,
    then the reader's own errors); MeshError naming the file and the problem."""
    ext = os.path.splitext(path)[1].lower()
    if ext not in READERS:
        raise MeshError(
            f"{path}: unsupported format '{ext or '(none)'}'; use one of "
            + ", ".join(sorted(READERS))
        )
    if not os.path.exists(path):
        raise MeshError(f"{path}: no such file")
    if not os.path.isfile(path):
        raise MeshError(f"{path}: not a regular file (a folder, device or pipe)")
    if os.path.getsize(path) == 0:
        raise MeshError(f"{path}: the file is empty")
    try:
        check_file(path, ext)
    except MeshCheckError as error:
        raise MeshError(f"{path}: cannot read it as {ext}: {error}") from error
    except OSError as error:
        raise MeshError(f"{path}: cannot open it: {error.strerror}") from error
    reader = READERS[ext]()
    reader.SetFileName(path)
    prefix = f"{path}: cannot read it as {ext}: "
    if ext in DATASET_FORMATS:
        return _read_dataset(reader, prefix)
    mesh = vtkPolyData()
    mesh.ShallowCopy(update(reader, error=MeshError, prefix=prefix, fallback="read error"))
    return mesh


class MeshReader(VTKPythonAlgorithmBase):
    """A pipeline source that reads its FileName with read_mesh when it updates:
    the checked reading of every mesh format, for pipelines (slicemap.simple).
    A file read_mesh refuses is an error (an ErrorEvent, as VTK's readers
    report them) and an empty output."""

    def __init__(self):
        super().__init__(nInputPorts=0, nOutputPorts=1, outputType="vtkPolyData")
        self._file_name = None

    def SetFileName(self, path):
        if path != self._file_name:
            self._file_name = path
            self.Modified()

    def GetFileName(self):
        return self._file_name

    def GetOutput(self, port=0):
        """The output vtkPolyData (as VTK's readers have it)."""
        return self.GetOutputDataObject(port)

    def RequestData(self, request, inInfo, outInfo):
        try:
            mesh = read_mesh(self._file_name or "")
        except MeshError as error:
            from vtkmodules.vtkCommonCore import vtkCommand, vtkOutputWindow

            text = f"ERROR: In {__file__}\n{type(self).__name__} (0x0): {error}"
            if self.HasObserver(vtkCommand.ErrorEvent):
                self.InvokeEvent(vtkCommand.ErrorEvent, text)
            else:
                vtkOutputWindow.GetInstance().DisplayErrorText(text + "\n")
            return 0
        vtkPolyData.GetData(outInfo, 0).ShallowCopy(mesh)
        return 1


def default_scene():
    """The built-in scene: a torus, a sphere and a box, disjoint closed surfaces (1 unit ~ 1 m)."""
    parts = vtkAppendPolyData()

    torus = vtkParametricFunctionSource()
    shape = vtkParametricTorus()
    shape.SetRingRadius(1.0)
    shape.SetCrossSectionRadius(0.3)
    torus.SetParametricFunction(shape)
    torus.SetUResolution(96)
    torus.SetVResolution(48)
    torus.GenerateTextureCoordinatesOff()
    torus.GenerateNormalsOff()
    weld = vtkCleanPolyData()  # the parametric seams become shared vertices: watertight
    weld.SetInputConnection(torus.GetOutputPort())
    weld.SetTolerance(1e-6)
    weld.ConvertPolysToLinesOff()  # collapsed seam triangles stay (zero area), no holes
    weld.ConvertLinesToPointsOff()
    tilt = vtkTransform()
    tilt.RotateX(90)
    tilt.Translate(1.0, 0.0, 0.0)
    moved = vtkTransformPolyDataFilter()
    moved.SetTransform(tilt)
    moved.SetInputConnection(weld.GetOutputPort())
    parts.AddInputConnection(moved.GetOutputPort())

    sphere = vtkSphereSource()
    sphere.SetRadius(0.5)
    sphere.SetCenter(-0.9, 0.0, 0.0)
    sphere.SetThetaResolution(64)
    sphere.SetPhiResolution(32)
    parts.AddInputConnection(sphere.GetOutputPort())

    box = vtkCubeSource()
    box.SetBounds(-2.6, -1.6, -0.5, 0.5, -0.9, 0.9)
    boxTriangles = vtkTriangleFilter()
    boxTriangles.SetInputConnection(box.GetOutputPort())
    parts.AddInputConnection(boxTriangles.GetOutputPort())

    parts.Update()
    scene = vtkPolyData()
    scene.ShallowCopy(parts.GetOutput())
    return scene
