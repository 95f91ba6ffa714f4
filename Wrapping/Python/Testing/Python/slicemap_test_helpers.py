# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Helpers shared by the Python tests of this folder (not a test itself)."""

import json
import os
import struct
import subprocess
import sys
import tempfile
import unittest


def run_slicemap(*args, env=None):
    """Run `python3 -m slicemap ARGS`; return (exit code, stdout, stderr)."""
    run = subprocess.run(
        [sys.executable, "-m", "slicemap", *args],
        capture_output=True,
        text=True,
        env=env or os.environ.copy(),
        timeout=300,
    )
    return run.returncode, run.stdout, run.stderr


class TemporaryDirectoryTestCase(unittest.TestCase):
    """A test case whose tests each get a fresh temporary folder (self.dir)."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)


# the formats whose writers have a binary and an ASCII form
BINARY_AND_ASCII = (".stl", ".ply", ".vtp", ".vtk", ".vtu")


def write_off(path, polydata):
    points = polydata.GetPoints()
    polys = polydata.GetPolys()
    with open(path, "w") as f:
        f.write(f"OFF\n{points.GetNumberOfPoints()} {polys.GetNumberOfCells()} 0\n")
        for i in range(points.GetNumberOfPoints()):
            f.write("{!r} {!r} {!r}\n".format(*points.GetPoint(i)))
        ids = polys.GetConnectivityArray()
        offsets = polys.GetOffsetsArray()
        for c in range(polys.GetNumberOfCells()):
            a, b = int(offsets.GetValue(c)), int(offsets.GetValue(c + 1))
            f.write(" ".join(str(n) for n in [b - a] + [int(ids.GetValue(k)) for k in range(a, b)]))
            f.write("\n")


def gltf_document(polydata, buffer_uri=None, translations=None):
    """A glTF 2.0 document of a triangle mesh, or of several (a list: a node
    each, translated by `translations`), float32 positions and uint32
    indices in one buffer, and that buffer's bytes, written by hand: VTK 9.1
    has no glTF writer for data, only a scene exporter."""
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy

    meshes = polydata if isinstance(polydata, (list, tuple)) else [polydata]
    data, views, accessors, nodes = b"", [], [], []
    for index, mesh in enumerate(meshes):
        points = vtk_to_numpy(mesh.GetPoints().GetData()).astype("<f4")
        polys = mesh.GetPolys()
        if polys.GetNumberOfCells() * 3 != polys.GetNumberOfConnectivityIds():
            raise ValueError("gltf_document writes triangles only")
        indices = vtk_to_numpy(polys.GetConnectivityArray()).astype("<u4")
        for array in (points, indices):
            views.append({"buffer": 0, "byteOffset": len(data), "byteLength": array.nbytes})
            data += array.tobytes()
        accessors.append(
            {
                "bufferView": 2 * index,
                "componentType": 5126,
                "count": len(points),
                "type": "VEC3",
                "min": numpy.min(points, 0).tolist(),
                "max": numpy.max(points, 0).tolist(),
            }
        )
        accessors.append(
            {
                "bufferView": 2 * index + 1,
                "componentType": 5125,
                "count": len(indices),
                "type": "SCALAR",
            }
        )
        node = {"mesh": index}
        if translations:
            node["translation"] = list(translations[index])
        nodes.append(node)
    buffer = {"byteLength": len(data), **({"uri": buffer_uri} if buffer_uri else {})}
    primitive = {"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}
    document = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": list(range(len(meshes)))}],
        "nodes": nodes,
        "meshes": [
            {"primitives": [dict(primitive, attributes={"POSITION": 2 * i}, indices=2 * i + 1)]}
            for i in range(len(meshes))
        ],
        "buffers": [buffer],
        "bufferViews": views,
        "accessors": accessors,
    }
    return document, data


def write_gltf(path, polydata, translations=None):
    """Write a triangle mesh (or several: see gltf_document) as .gltf (JSON +
    NAME.bin beside it) or .glb."""
    if path.endswith(".gltf"):
        name = os.path.splitext(os.path.basename(path))[0] + ".bin"
        document, data = gltf_document(polydata, name, translations)
        with open(os.path.join(os.path.dirname(path), name), "wb") as f:
            f.write(data)
        with open(path, "w") as f:
            json.dump(document, f)
        return
    document, data = gltf_document(polydata, translations=translations)
    text = json.dumps(document).encode()
    text += b" " * (-len(text) % 4)
    data += b"\0" * (-len(data) % 4)
    with open(path, "wb") as f:
        f.write(b"glTF" + struct.pack("<II", 2, 28 + len(text) + len(data)))
        f.write(struct.pack("<I", len(text)) + b"JSON" + text)
        f.write(struct.pack("<I", len(data)) + b"BIN\0" + data)


def write_mesh(path, polydata, binary=True):
    """Write `polydata` by `path`'s extension: VTK's writers (.vtu: as an
    unstructured grid; .vtm: two blocks, the first half of the cells and the
    rest), write_off and write_gltf."""
    from vtkmodules.vtkIOGeometry import vtkOBJWriter, vtkSTLWriter
    from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
    from vtkmodules.vtkIOPLY import vtkPLYWriter
    from vtkmodules.vtkIOXML import (
        vtkXMLMultiBlockDataWriter,
        vtkXMLPolyDataWriter,
        vtkXMLUnstructuredGridWriter,
    )

    ext = os.path.splitext(path)[1]
    if ext == ".off":
        write_off(path, polydata)
        return
    if ext in (".glb", ".gltf"):
        write_gltf(path, polydata)
        return
    writer = {
        ".stl": vtkSTLWriter,
        ".obj": vtkOBJWriter,
        ".ply": vtkPLYWriter,
        ".vtp": vtkXMLPolyDataWriter,
        ".vtk": vtkPolyDataWriter,
        ".vtu": vtkXMLUnstructuredGridWriter,
        ".vtm": vtkXMLMultiBlockDataWriter,
    }[ext]()
    writer.SetFileName(path)
    writer.SetInputData(
        {".vtu": unstructured_grid, ".vtm": two_blocks}.get(ext, lambda mesh: mesh)(polydata)
    )
    if ext in (".stl", ".ply", ".vtk"):
        (writer.SetFileTypeToBinary if binary else writer.SetFileTypeToASCII)()
    if ext in (".vtp", ".vtu"):
        (writer.SetDataModeToAppended if binary else writer.SetDataModeToAscii)()
    writer.Write()


def unstructured_grid(polydata):
    from vtkmodules.vtkFiltersCore import vtkAppendFilter

    append = vtkAppendFilter()
    append.AddInputData(polydata)
    append.Update()
    return append.GetOutput()


def two_blocks(polydata):
    """A multiblock of two leaves: the first half of the cells (polydata) and
    the rest (an unstructured grid)."""
    from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet
    from vtkmodules.vtkFiltersExtraction import vtkExtractCells

    blocks = vtkMultiBlockDataSet()
    half = polydata.GetNumberOfCells() // 2
    for index, (first, last) in enumerate(((0, half - 1), (half, polydata.GetNumberOfCells() - 1))):
        part = vtkExtractCells()
        part.SetInputData(polydata)
        part.AddCellRange(first, last)
        part.Update()
        leaf = part.GetOutput()
        if index == 0:
            from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter

            surface = vtkGeometryFilter()
            surface.SetInputData(leaf)
            surface.Update()
            leaf = surface.GetOutput()
        blocks.SetBlock(index, leaf)
    return blocks
