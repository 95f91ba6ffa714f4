# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Debian's python3 with the VTK 9.1 build: voxelize the mesh with each case
of slicemap_cases through the wrapped vtkSlicemapAutoVoxelizer (the class
of the plugin's Voxelize), and require the volume that pvpython wrote with
the plugin (TestParaViewVoxelize.py) to be the same bit for bit: extent,
origin, spacing, every point and field array; and the backend that ran in
pvpython to be the one that ran here (Backend Auto: exact on llvmpipe).

Usage: python3 TestParaViewMatchesVTK.py MESH OUTPUT_DIR"""

import os
import sys

from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLImageDataWriter

from slicemap import pipeline
from slicemap.vtkFiltersSlicemapAuto import vtkSlicemapAutoVoxelizer
from slicemap.vtkIOSlicemapGeometry import vtkSlicemapOFFReader

from slicemap_cases import CASES, RESOLVED_FILL_RULE, SPHERES

# ParaView's names (from the labels) that are not their setters'
SETTERS = {"VolumeFraction": "GenerateVolumeFraction", "SignedDistance": "GenerateSignedDistance"}


def configure(voxelizer, properties):
    """ParaView's property names are the setters' (enumerations: SetXToY),
    but for SETTERS."""
    for key, value in properties.items():
        key = SETTERS.get(key, key)
        if isinstance(value, str):
            getattr(voxelizer, f"Set{key}To{value}")()
        else:
            getattr(voxelizer, f"Set{key}")(value)


def read(path):
    reader = vtkXMLImageDataReader()
    reader.SetFileName(path)
    pipeline.update(reader)
    return reader.GetOutput()


def arrays(data):
    """Every array of point and field data by name, as bytes."""
    found = {}
    for kind, attributes in (("point", data.GetPointData()), ("field", data.GetFieldData())):
        for i in range(attributes.GetNumberOfArrays()):
            array = attributes.GetAbstractArray(i)
            found[(kind, array.GetName())] = (array.GetDataTypeAsString(), bytes(memoryview(array)))
    return found


def compare(name, ours, theirs):
    for what in ("GetExtent", "GetOrigin", "GetSpacing"):
        if getattr(ours, what)() != getattr(theirs, what)():
            raise SystemExit(
                f"{name}: {what[3:]} {getattr(theirs, what)()} from ParaView, "
                f"{getattr(ours, what)()} from VTK 9.1"
            )
    a, b = arrays(ours), arrays(theirs)
    if a.keys() != b.keys():
        raise SystemExit(f"{name}: arrays {sorted(b)} from ParaView, {sorted(a)} from VTK 9.1")
    for key in a:
        if a[key] != b[key]:
            raise SystemExit(f"{name}: {key[0]} array {key[1]} differs")
    return sum(a[("point", "Occupancy")][1])


def main(mesh, output):
    reader = vtkSlicemapOFFReader()
    reader.SetFileName(mesh)
    for name, case in CASES.items():
        voxelizer = vtkSlicemapAutoVoxelizer()
        source = reader
        if name in SPHERES:
            source = vtkSphereSource()
            configure(source, SPHERES[name])
        voxelizer.SetInputConnection(source.GetOutputPort())
        configure(voxelizer, case)
        # Through the same writer and reader, so the files' formatting of
        # the geometry cannot differ.
        path = os.path.join(output, f"vtk-{name}.vti")
        writer = vtkXMLImageDataWriter()
        writer.SetInputConnection(voxelizer.GetOutputPort())
        writer.SetFileName(path)
        pipeline.update(writer, run=writer.Write)
        count = compare(name, read(path), read(os.path.join(output, f"paraview-{name}.vti")))
        fill = RESOLVED_FILL_RULE.get(name, voxelizer.GetResolvedFillRule())
        if voxelizer.GetResolvedFillRule() != fill:
            raise SystemExit(
                f"{name}: fill rule {voxelizer.GetResolvedFillRule()}, expected {fill}"
            )
        with open(os.path.join(output, f"paraview-{name}.backend")) as backend:
            theirs = int(backend.read())
        if theirs != voxelizer.GetLastBackend():
            raise SystemExit(
                f"{name}: backend {theirs} in ParaView, {voxelizer.GetLastBackend()} in VTK 9.1"
            )
        print(
            f"{name}: the same {count} voxels set, {voxelizer.GetBackendAsString()} backend "
            f"ran {'GPU' if theirs == vtkSlicemapAutoVoxelizer.GPU else 'Exact'} in both"
        )


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    main(*sys.argv[1:])
