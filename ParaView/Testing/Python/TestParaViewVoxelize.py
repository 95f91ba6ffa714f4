# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvpython: load the plugin, voxelize a mesh with each case of
slicemap_cases through the Voxelize filter, write each volume as
<output>/paraview-<case>.vti and the backend that ran (Last Backend) as
<output>/paraview-<case>.backend (compared by TestParaViewMatchesVTK.py),
and check what ParaView itself reports of the result; then that .off and
.vdb files open with the plugin's readers and .vdb is saved with its writer,
a label volume as a label grid with its table.

Usage: pvpython TestParaViewVoxelize.py PLUGIN MESH OUTPUT_DIR"""

import os
import sys

from paraview.simple import LoadPlugin, OpenDataFile, SaveData, Sphere

from slicemap_cases import CASES, RESOLVED_FILL_RULE, SPHERES


def check_formats(mesh, voxels, output):
    """The readers and the writer are registered for their extensions."""
    reader = OpenDataFile(mesh)
    if reader.GetXMLName() != "SlicemapOFFReader":
        raise SystemExit(f"{mesh} opened with {reader.GetXMLName()}")
    path = os.path.join(output, "paraview-solid.vdb")
    SaveData(path, proxy=voxels)
    back = OpenDataFile(path)
    back.UpdatePipeline()
    if back.GetXMLName() != "SlicemapOpenVDBReader":
        raise SystemExit(f"{path} opened with {back.GetXMLName()}")
    ours, theirs = voxels.GetDataInformation(), back.GetDataInformation()
    if theirs.GetExtent() != ours.GetExtent() or back.PointData["Occupancy"].GetRange() != (
        0.0,
        1.0,
    ):
        raise SystemExit(f"{path}: extent {theirs.GetExtent()} read back, {ours.GetExtent()} saved")


def check_label_grid(source, output):
    """A label volume of two blocks saved as a label grid holds its Labels and,
    as the grid's metadata, the table of its field data."""
    from paraview import servermanager
    from paraview.simple import GroupDatasets

    parts = GroupDatasets(Input=[source, Sphere(Center=[0.2, 0.0, 0.0], Radius=0.3)])
    voxels = Voxelize(Input=parts, Dimensions=[30, 28, 26], Mode="Solid", Backend="Exact")
    voxels.LabelSource = "Blocks"
    voxels.UpdatePipeline()
    path = os.path.join(output, "paraview-labels.vdb")
    SaveData(path, proxy=voxels, GridType="Labels")
    back = OpenDataFile(path)
    back.UpdatePipeline()
    ids = servermanager.Fetch(back).GetFieldData().GetArray("LabelIds")
    table = [ids.GetValue(i) for i in range(ids.GetNumberOfTuples())] if ids else None
    ranges = back.PointData["Labels"].GetRange(), voxels.PointData["Labels"].GetRange()
    if table != [1, 2] or ranges[0] != ranges[1]:
        raise SystemExit(f"{path}: label ids {table}, Labels {ranges[0]} (saved {ranges[1]})")


def last_backend(voxels):
    """The information property Last Backend: 1 GPU, 2 Exact."""
    voxels.SMProxy.UpdatePropertyInformation()
    return voxels.SMProxy.GetProperty("LastBackend").GetElement(0)


def resolved_defaults(name, voxels):
    """The dims the default update used (256 along the longest side), after
    checking that it chose a solid under the case's RESOLVED_FILL_RULE."""
    voxels.SMProxy.UpdatePropertyInformation()
    dims = [voxels.SMProxy.GetProperty("ResolvedDimensions").GetElement(i) for i in range(3)]
    mode = voxels.SMProxy.GetProperty("ResolvedMode").GetElement(0)
    fill = voxels.SMProxy.GetProperty("ResolvedFillRule").GetElement(0)
    if max(dims) != 256 or (mode, fill) != (1, RESOLVED_FILL_RULE[name]):
        raise SystemExit(
            f"{name}: dims {dims}, mode {mode} and fill rule {fill}, expected 256 along "
            f"the longest side, 1 (Solid) and {RESOLVED_FILL_RULE[name]}"
        )
    return dims


def main(plugin, mesh, output):
    LoadPlugin(plugin, ns=globals())
    reader = SlicemapOFFReader(FileName=mesh)
    solid = None
    for name, case in CASES.items():
        source = Sphere(**SPHERES[name]) if name in SPHERES else reader
        voxels = Voxelize(Input=source, **case)
        voxels.UpdatePipeline()
        with open(os.path.join(output, f"paraview-{name}.backend"), "w") as backend:
            backend.write(f"{last_backend(voxels)}\n")
        info = voxels.GetDataInformation()
        expected = 1
        for n in case.get("Dimensions") or resolved_defaults(name, voxels):
            expected *= n
        if info.GetNumberOfPoints() != expected:
            raise SystemExit(f"{name}: {info.GetNumberOfPoints()} voxels, expected {expected}")
        occupancy = voxels.PointData["Occupancy"].GetRange()
        if occupancy != (0.0, 1.0):
            raise SystemExit(f"{name}: Occupancy range {occupancy}, expected (0, 1)")
        SaveData(os.path.join(output, f"paraview-{name}.vti"), proxy=voxels)
        # The filter's count, through its information-only property.
        voxels.SMProxy.UpdatePropertyInformation()
        count = voxels.SMProxy.GetProperty("NumberOfOccupiedVoxels").GetElement(0)
        print(f"{name}: {count} of {expected} voxels set")
        solid = voxels if name == "solid" else solid
    check_formats(mesh, solid, output)
    check_label_grid(reader, output)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    main(*sys.argv[1:])
