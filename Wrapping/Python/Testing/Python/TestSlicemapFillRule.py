# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""The command line's fill rules and defaults: without --mode a closed mesh gives
a nonzero solid and an open one a conservative surface; --fill parity|nonzero
on overlapping parts (two spheres: the lens), a flipped part, a part with a
quarter of its triangles flipped (made consistent), the union volume.
test_gpu_nonzero_equals_exact checks the GPU backend against the exact one.
TestDefaults: one set of defaults (the filters'), the same dims and voxels
through every entry point with no options: the CLI, slicemap.simple, the
wrapped filters and ParaView's Voxelize as its XML sets it up
(slicemap.pyvista in TestSlicemapPyVista, which runs in the PyVista venv).
"""

import json
import os
import unittest

from slicemap_test_helpers import TemporaryDirectoryTestCase
from slicemap_test_helpers import run_slicemap as slicemap

DATA = os.environ.get("SLICEMAP_TEST_DATA", "")
BUNNY = os.path.join(DATA, "meshes", "bunny00.off")
HOLES = os.path.join(DATA, "meshes", "holes.off")
CAMEL = os.path.join(DATA, "meshes", "camel.off")
HERE = os.path.dirname(os.path.abspath(__file__))
PARAVIEW_XML = os.path.join(
    HERE, "..", "..", "..", "..", "ParaView", "Plugin", "SlicemapFilters.xml"
)


def last_json(stdout):
    return json.loads(stdout.strip().splitlines()[-1])


def write_stl(path, parts):
    """Append the polydata `parts` (not booleaned) into one binary STL."""
    from vtkmodules.vtkFiltersCore import vtkAppendPolyData
    from vtkmodules.vtkIOGeometry import vtkSTLWriter

    append = vtkAppendPolyData()
    for part in parts:
        append.AddInputData(part)
    writer = vtkSTLWriter()
    writer.SetInputConnection(append.GetOutputPort())
    writer.SetFileName(path)
    writer.SetFileTypeToBinary()
    writer.Write()


def sphere(center, radius=1.0, flip=False):
    from vtkmodules.vtkFiltersCore import vtkReverseSense
    from vtkmodules.vtkFiltersSources import vtkSphereSource

    source = vtkSphereSource()
    source.SetCenter(*center)
    source.SetRadius(radius)
    source.SetThetaResolution(32)
    source.SetPhiResolution(16)
    source.Update()
    if not flip:
        return source.GetOutput()
    reverse = vtkReverseSense()
    reverse.SetInputData(source.GetOutput())
    reverse.ReverseCellsOn()
    reverse.Update()
    return reverse.GetOutput()


def scrambled(mesh, every):
    """`mesh` with every `every`-th triangle reversed; and how many were."""
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    polys = vtkCellArray()
    flipped = 0
    for c in range(mesh.GetNumberOfCells()):
        ids = [mesh.GetCell(c).GetPointId(k) for k in range(3)]
        if c % every == 0:
            ids[1], ids[2] = ids[2], ids[1]
            flipped += 1
        polys.InsertNextCell(3, ids)
    result = vtkPolyData()
    result.SetPoints(mesh.GetPoints())
    result.SetPolys(polys)
    return result, flipped


def box(bounds):
    from vtkmodules.vtkFiltersCore import vtkTriangleFilter
    from vtkmodules.vtkFiltersSources import vtkCubeSource

    cube = vtkCubeSource()
    cube.SetBounds(*bounds)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(cube.GetOutputPort())
    triangles.Update()
    return triangles.GetOutput()


class TestFillRule(TemporaryDirectoryTestCase):
    def voxelize(self, path, *options):
        out = self.path("out.vti")
        code, stdout, stderr = slicemap("voxelize", path, "-o", out, "--stats", "--quiet", *options)
        self.assertEqual(code, 0, stderr)
        return last_json(stdout), stderr

    def two_spheres(self):
        path = self.path("two-spheres.stl")
        write_stl(path, [sphere((0, 0, 0)), sphere((1, 0, 0))])
        return path

    def test_default_closed_mesh(self):
        out = self.path("bunny.vti")
        code, stdout, stderr = slicemap(
            "voxelize", BUNNY, "-o", out, "--dims", "32", "32", "32", "--stats"
        )
        self.assertEqual(code, 0, stderr)
        stats = last_json(stdout)
        self.assertEqual((stats["mode"], stats["fill"]), ("solid", "nonzero"))
        self.assertIn("mode solid, fill nonzero (default for a closed mesh)", stderr)
        self.assertEqual(stats["open_edges"], 0)
        self.assertEqual(stats["self_intersections"], 0)
        self.assertEqual(stats["components"], 1)
        self.assertEqual(stats["inconsistent_components"], 0)
        self.assertGreater(stats["occupied_voxels"], 0)

    def test_default_open_mesh(self):
        stats, stderr = self.voxelize(HOLES, "--dims", "32", "32", "32")
        self.assertEqual((stats["mode"], stats["fill"]), ("conservative", None))
        code, stdout, stderr = slicemap(
            "voxelize", HOLES, "-o", self.path("h.vti"), "--dims", "32", "32", "32"
        )
        self.assertIn("mode conservative (default for an open mesh)", stderr)
        self.assertGreater(stats["occupied_voxels"], 0)
        self.assertIsNone(stats["self_intersections"])

    def test_default_scene(self):
        code, stdout, stderr = slicemap(
            "voxelize", "-o", self.path("scene.vti"), "--dims", "64", "16", "32", "--stats"
        )
        self.assertEqual(code, 0, stderr)
        stats = last_json(stdout)
        self.assertEqual((stats["mode"], stats["fill"]), ("solid", "nonzero"))
        self.assertIn("(default for the built-in scene)", stderr)
        self.assertGreater(stats["occupied_voxels"], 0)

    def test_fill_exact_two_spheres(self):
        path = self.two_spheres()
        counts = {}
        for fill in ("parity", "nonzero"):
            stats, stderr = self.voxelize(
                path,
                "--mode",
                "solid",
                "--fill",
                fill,
                "--backend",
                "exact",
                "--dims",
                "64",
                "32",
                "32",
            )
            self.assertEqual(stats["fill"], fill)
            self.assertGreater(stats["self_intersections"], 0)
            self.assertIn("pairs of triangles intersect", stderr)
            self.assertEqual(stats["components"], 2 if fill == "nonzero" else -1)
            counts[fill] = stats["occupied_voxels"]
        # the lens: empty under parity, filled under nonzero
        self.assertGreater(counts["nonzero"], counts["parity"] + 1000)
        from vtkmodules.util.numpy_support import vtk_to_numpy
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader

        reader = vtkXMLImageDataReader()
        reader.SetFileName(self.path("out.vti"))  # the nonzero run
        reader.Update()
        image = reader.GetOutput()
        occupancy = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(32, 32, 64)
        row = occupancy[16, 16]
        filled = row.nonzero()[0]
        self.assertEqual(list(filled), list(range(filled[0], filled[-1] + 1)))  # no hole

    def test_gpu_nonzero_equals_exact(self):
        path = self.two_spheres()
        options = ("--mode", "solid", "--dims", "64", "32", "32")
        gpu = {
            fill: self.voxelize(path, *options, "--fill", fill)[0]["occupied_voxels"]
            for fill in ("parity", "nonzero")
        }
        exact, _ = self.voxelize(path, *options, "--fill", "nonzero", "--backend", "exact")
        # equal off ties (counts only here: at most 0.1% of the voxels may be ties;
        # the property test compares voxel by voxel)
        self.assertLessEqual(
            abs(gpu["nonzero"] - exact["occupied_voxels"]), 0.001 * exact["occupied_voxels"]
        )
        self.assertGreater(gpu["nonzero"], gpu["parity"] + 1000)  # the lens

    def test_flipped_part_fills(self):
        flipped, upright = self.path("flipped.stl"), self.path("upright.stl")
        write_stl(flipped, [sphere((0, 0, 0), flip=True), sphere((3, 0, 0))])
        write_stl(upright, [sphere((0, 0, 0)), sphere((3, 0, 0))])
        options = ("--mode", "solid", "--backend", "exact", "--dims", "64", "24", "24")
        a, stderr = self.voxelize(flipped, *options)
        b, _ = self.voxelize(upright, *options)
        self.assertEqual(a["reversed_components"], 1)
        self.assertEqual(a["inward_components"], 1)
        self.assertIn("reversed, so they fill", stderr)
        self.assertEqual(b["reversed_components"], 0)
        self.assertEqual(a["occupied_voxels"], b["occupied_voxels"])
        parity, _ = self.voxelize(flipped, *options, "--fill", "parity")
        self.assertEqual(parity["reversed_components"], -1)  # parity: not counted
        self.assertEqual(parity["occupied_voxels"], b["occupied_voxels"])

    def test_scrambled_part_fills(self):
        # an STL is a soup: welded by coordinates, then made consistent
        path, upright = self.path("scrambled.stl"), self.path("upright.stl")
        part, flipped = scrambled(sphere((0, 0, 0)), 4)
        write_stl(path, [part, sphere((3, 0, 0))])
        write_stl(upright, [sphere((0, 0, 0)), sphere((3, 0, 0))])
        options = ("--mode", "solid", "--backend", "exact", "--dims", "64", "24", "24")
        a, stderr = self.voxelize(path, *options)
        b, _ = self.voxelize(upright, *options)
        self.assertEqual(a["components"], 2)
        self.assertEqual(a["inconsistent_components"], 1)
        self.assertEqual(a["repaired_components"], 1)
        self.assertEqual(a["non_orientable_components"], 0)
        self.assertEqual(a["flipped_triangles"], flipped)
        self.assertIn(
            f"1 of 2 components were inconsistently oriented (neighbouring triangles "
            f"disagreed on which side is out): {flipped} triangles flipped to agree with the "
            "majority of each",
            stderr,
        )
        self.assertEqual(b["flipped_triangles"], 0)
        self.assertEqual(a["occupied_voxels"], b["occupied_voxels"])
        parity, _ = self.voxelize(path, *options, "--fill", "parity")
        self.assertEqual(parity["flipped_triangles"], -1)  # parity: not counted

    def test_simple_fill_rule(self):
        from slicemap.simple import Fetch, Voxelize

        path = self.two_spheres()
        counts = {}
        for fill in ("Parity", "NonZero"):
            vox = Voxelize(
                Input=path, Dimensions=[48, 24, 24], Mode="Solid", Backend="Exact", FillRule=fill
            )
            Fetch(vox)
            self.assertEqual(vox.GetFillRuleAsString(), fill)
            counts[fill] = vox.GetNumberOfOccupiedVoxels()
        self.assertGreater(counts["NonZero"], counts["Parity"])
        with self.assertRaises(ValueError):
            Voxelize(Input=path, FillRule="evenodd")

    def test_volume_of_overlapping_boxes(self):
        path = self.path("boxes.stl")
        write_stl(path, [box((0, 2, 0, 2, 0, 2)), box((1, 3, 0.5, 2.5, 0.25, 1.75))])
        union = 8.0 + 2 * 2 * 1.5 - 1 * 1.5 * 1.5
        results = {}
        for fill in ("nonzero", "parity"):
            code, stdout, stderr = slicemap(
                "volume",
                path,
                "--dims",
                "60",
                "50",
                "40",
                "--backend",
                "exact",
                "--fill",
                fill,
                "--stats",
            )
            self.assertEqual(code, 0, stderr)
            results[fill] = last_json(stdout)
            self.assertEqual(results[fill]["fill"], fill)
        nonzero = results["nonzero"]
        self.assertLessEqual(nonzero["lower"], union)
        self.assertGreaterEqual(nonzero["upper"], union)
        self.assertLessEqual(abs(nonzero["volume"] - union), nonzero["error_bound"])
        self.assertLess(abs(nonzero["volume"] - union), 0.01 * union)
        # parity drops the overlap (2.25)
        self.assertLess(results["parity"]["volume"], union - 2.0)


def paraview_defaults():
    """The default_values of Voxelize's properties in the ParaView XML, by name."""
    import xml.etree.ElementTree as ElementTree

    proxy = ElementTree.parse(PARAVIEW_XML).find(".//SourceProxy[@name='Voxelize']")
    return {
        p.get("name"): [float(v) for v in p.get("default_values").split()]
        for p in proxy
        if p.get("default_values") is not None
    }


class TestDefaults(TemporaryDirectoryTestCase):
    """The same mesh through each entry point, no options: the same grid, mode and voxels."""

    def occupancy(self, image):
        from slicemap.arrays import volume_array

        return volume_array(image).copy()

    def entry_points(self, path):
        """{entry point: (dims, mode, fill, occupancy)}."""
        from slicemap import vtkSlicemapAutoVoxelizer
        from slicemap.formats import read_volume
        from slicemap.scenes import read_mesh
        from slicemap.simple import Fetch, Voxelize

        results = {}
        out = self.path("cli.vti")
        code, stdout, stderr = slicemap("voxelize", path, "-o", out, "--stats")
        self.assertEqual(code, 0, stderr)
        stats = last_json(stdout)
        results["cli"] = (
            tuple(stats["dims"]),
            stats["mode"],
            stats["fill"],
            self.occupancy(read_volume(out)),
        )
        mesh = read_mesh(path)
        filters = {
            "simple": Voxelize(Input=path),
            "vtkSlicemapAutoVoxelizer": vtkSlicemapAutoVoxelizer(),
        }
        paraview = vtkSlicemapAutoVoxelizer()
        xml = paraview_defaults()
        paraview.SetDimensions(*[int(v) for v in xml["Dimensions"]])
        paraview.SetLongestDimension(int(xml["LongestDimension"][0]))
        paraview.SetMode(int(xml["Mode"][0]))
        paraview.SetFillRule(int(xml["FillRule"][0]))
        paraview.SetBackend(int(xml["Backend"][0]))
        filters["paraview-xml"] = paraview
        for name, filt in filters.items():
            if name != "simple":
                filt.SetInputData(mesh)
            image = Fetch(filt)
            mode = filt.GetResolvedModeAsString().lower()
            results[name] = (
                tuple(filt.GetResolvedDimensions()),
                mode,
                filt.GetResolvedFillRuleAsString().lower() if mode == "solid" else None,
                self.occupancy(image),
            )
        return results

    def check(self, path, mode, dims=None, fill="nonzero"):
        import numpy

        results = self.entry_points(path)
        reference = results["cli"]
        for name, (got_dims, got_mode, got_fill, occupancy) in results.items():
            with self.subTest(mesh=os.path.basename(path), entry=name):
                self.assertEqual(got_dims, dims or reference[0])
                self.assertEqual((got_mode, got_fill), (mode, fill if mode == "solid" else None))
                self.assertTrue(numpy.array_equal(occupancy, reference[3]))
        return reference

    def test_camel(self):
        occupancy = self.check(CAMEL, "solid", (78, 250, 256))[3]
        self.assertEqual(int(occupancy.sum()), 748275)

    def test_generated_closed_and_open(self):
        from vtkmodules.vtkFiltersSources import vtkSphereSource

        # the open sphere encloses a volume: a winding solid
        for name, start, fill in (("closed", 0.0, "nonzero"), ("open", 25.0, "winding")):
            source = vtkSphereSource()
            source.SetRadius(1.0)
            source.SetCenter(0.2, 0.1, -0.3)
            source.SetThetaResolution(20)
            source.SetPhiResolution(14)
            source.SetStartPhi(start)
            source.Update()
            path = self.path(f"{name}.stl")
            write_stl(path, [source.GetOutput()])
            self.check(path, "solid", fill=fill)

    def test_sheet(self):
        from vtkmodules.vtkFiltersSources import vtkPlaneSource

        source = vtkPlaneSource()  # a sheet encloses no volume: a conservative surface
        source.SetResolution(16, 9)
        source.SetNormal(0.3, 0.2, 1.0)
        source.Update()
        path = self.path("sheet.stl")
        write_stl(path, [source.GetOutput()])
        self.check(path, "conservative")

    def test_paraview_xml_defaults_are_the_filters(self):
        from slicemap import vtkSlicemapAutoVoxelizer

        xml = paraview_defaults()
        filt = vtkSlicemapAutoVoxelizer()
        self.assertEqual(xml["Dimensions"], list(filt.GetDimensions()))
        self.assertEqual(xml["LongestDimension"], [filt.GetLongestDimension()])
        self.assertEqual(xml["Mode"], [filt.GetMode()])
        self.assertEqual(xml["Mode"], [filt.AUTO_MODE])
        self.assertEqual(xml["FillRule"], [filt.GetFillRule()])
        self.assertEqual(xml["BoundsPadding"], [filt.GetBoundsPadding()])


if __name__ == "__main__":
    unittest.main()
