# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""The command line's fill rules and defaults: without --mode a closed mesh gives
a nonzero solid, an open one that encloses a volume a winding solid and a sheet
a conservative surface; --fill parity|nonzero on overlapping parts (two
spheres: the lens), a flipped part, a part with a quarter of its triangles
flipped (made consistent), the union volume. TestWindingRule: --fill
winding on a closed sphere (nonzero, bit for bit), a sphere with one polar hole
(w > 1/2 is the polyhedron its planar cap closes: that one's nonzero solid, and
its volume) and one with two (w summed over the triangles in numpy).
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


def open_sphere(start_phi, end_phi=180.0, resolution=24):
    """A unit sphere around the origin from latitude `start_phi` to `end_phi`
    (degrees): a polar hole where either stops short of 0 or 180."""
    from vtkmodules.vtkFiltersSources import vtkSphereSource

    source = vtkSphereSource()
    source.SetRadius(1.0)
    source.SetStartPhi(start_phi)
    source.SetEndPhi(end_phi)
    source.SetThetaResolution(resolution)
    source.SetPhiResolution(resolution)
    source.Update()
    return source.GetOutput()


def capped(mesh):
    """`mesh` (an open sphere) closed by fan caps: each open edge a -> b, as
    its triangle lists it, gets the triangle (b, a, c), c the centre of a's
    ring (every ring lies in a plane z = constant). Returns (the closed
    polydata, its volume: the divergence theorem's sum of det(p, q, r) / 6)."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    cells = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    edges = {(t[i], t[(i + 1) % 3]) for t in cells for i in range(3)}
    rows = [list(t) for t in cells]
    centres = {}
    for a, b in edges:
        if (b, a) not in edges:
            z = round(points[a, 2], 12)
            if z not in centres:
                centres[z] = len(points) + len(centres)
            rows.append([b, a, centres[z]])
    points = np.vstack([points] + [[(0.0, 0.0, z)] for z in centres])
    triangles = np.array(rows)
    p, q, r = (points[triangles[:, i]] for i in range(3))
    volume = float(np.einsum("ij,ij->i", p, np.cross(q, r)).sum() / 6.0)
    closed = vtkPolyData()
    closed.SetPoints(vtkPoints())
    for x in points:
        closed.GetPoints().InsertNextPoint(*x)
    closed.SetPolys(vtkCellArray())
    for row in rows:
        closed.GetPolys().InsertNextCell(3, [int(i) for i in row])
    return closed, volume


def winding_numbers(mesh, centres):
    """The generalized winding number of `mesh` at each of `centres` (n x 3):
    the triangles' signed solid angles (Van Oosterom and Strackee) over 4 pi."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    def dot(x, y):
        return np.einsum("ij,ij->i", x, y)

    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    cells = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    total = np.zeros(len(centres))
    for triangle in cells:
        a, b, c = (points[i] - centres for i in triangle)
        la, lb, lc = (np.linalg.norm(x, axis=1) for x in (a, b, c))
        below = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb
        total += 2 * np.arctan2(dot(a, np.cross(b, c)), below)
    return total / (4 * np.pi)


def read_occupancy(path):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader

    reader = vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    return vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).copy()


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
        path = self.path("open.stl")
        write_stl(path, [open_sphere(25.0, 155.0)])
        stats, stderr = self.voxelize(path, "--dims", "32", "32", "32")
        self.assertEqual((stats["mode"], stats["fill"]), ("solid", "winding"))
        self.assertIsNone(stats["fill_requested"])
        code, stdout, stderr = slicemap(
            "voxelize", path, "-o", self.path("h.vti"), "--dims", "32", "32", "32"
        )
        self.assertIn(
            "mode solid, fill winding (default for an open mesh that encloses a volume)", stderr
        )
        self.assertGreater(stats["occupied_voxels"], 0)
        self.assertEqual(stats["boundary_loops"], 2)
        # holes.off is a sheet (its holes' caps have more than its area): conservative
        stats, _ = self.voxelize(HOLES, "--dims", "32", "32", "32")
        self.assertEqual((stats["mode"], stats["fill"]), ("conservative", None))
        self.assertGreaterEqual(stats["cap_area_fraction"], 0.6)
        self.assertIsNone(stats["self_intersections"])
        # parity has no solid for an open mesh: auto keeps it conservative
        stats, _ = self.voxelize(path, "--dims", "32", "32", "32", "--fill", "parity")
        self.assertEqual((stats["mode"], stats["fill"]), ("conservative", None))
        code, stdout, stderr = slicemap(
            "voxelize",
            path,
            "-o",
            self.path("h.vti"),
            "--dims",
            "32",
            "32",
            "32",
            "--fill",
            "parity",
        )
        self.assertIn("mode conservative (default for an open mesh under --fill parity)", stderr)

    def test_default_sheet(self):
        from vtkmodules.vtkFiltersSources import vtkPlaneSource

        plane = vtkPlaneSource()
        plane.SetResolution(8, 8)
        plane.Update()
        path = self.path("sheet.stl")
        write_stl(path, [plane.GetOutput()])
        code, stdout, stderr = slicemap(
            "voxelize", path, "-o", self.path("s.vti"), "--dims", "16", "16", "16", "--stats"
        )
        self.assertEqual(code, 0, stderr)
        stats = last_json(stdout)
        self.assertEqual((stats["mode"], stats["fill"]), ("conservative", None))
        self.assertIn("mode conservative (default for a sheet", stderr)
        self.assertEqual(stats["boundary_loops"], 1)
        self.assertAlmostEqual(stats["cap_area_fraction"], 1.0, places=12)  # the cap: the plane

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


class TestWindingRule(TemporaryDirectoryTestCase):
    """--fill winding: nonzero on closed meshes, the capped solid of open ones."""

    OPTIONS = ("--dims", "40", "40", "40", "--backend", "exact", "--quiet", "--stats")

    def run_fill(self, path, *fill):
        out = self.path("out.vti")
        code, stdout, stderr = slicemap("voxelize", path, "-o", out, *self.OPTIONS, *fill)
        self.assertEqual(code, 0, stderr)
        return last_json(stdout), read_occupancy(out)

    def test_choices(self):
        from slicemap.simple import Fetch, Voxelize

        path = self.path("sphere.stl")
        write_stl(path, [sphere((0, 0, 0))])
        for command in (["voxelize", path, "-o", self.path("o.vti")], ["volume", path]):
            with self.subTest(command=command[0]):
                code, _, stderr = slicemap(*command, "--fill", "windng")
                self.assertEqual(code, 2, stderr)
                self.assertIn("invalid choice: 'windng'", stderr)
                self.assertIn("'winding'", stderr)
        code, help_text, stderr = slicemap("voxelize", "--help")
        self.assertIn("generalized winding number > 1/2", " ".join(help_text.split()))
        vox = Voxelize(Input=path, Dimensions=[16, 16, 16], Backend="Exact", FillRule="Winding")
        Fetch(vox)
        self.assertEqual(vox.GetResolvedFillRuleAsString(), "Winding")
        with self.assertRaises(ValueError):
            Voxelize(Input=path, FillRule="Windng")

    def test_closed_sphere_is_nonzero(self):
        import numpy as np

        path = self.path("sphere.stl")
        write_stl(path, [sphere((0.1, 0.2, -0.3))])
        nonzero, nonzero_voxels = self.run_fill(path, "--fill", "nonzero")
        winding, winding_voxels = self.run_fill(path, "--fill", "winding")
        self.assertTrue(np.array_equal(winding_voxels, nonzero_voxels))  # bit for bit
        self.assertEqual((winding["mode"], winding["fill"]), ("solid", "winding"))
        self.assertEqual(winding["fill_requested"], "winding")
        self.assertEqual(winding["open_edges"], 0)
        self.assertEqual(winding["boundary_loops"], 0)
        self.assertEqual(winding["winding_samples"], 0)
        self.assertEqual(winding["cap_area_fraction"], 0.0)
        # nonzero: the winding rule's statistics are not computed
        self.assertEqual(nonzero["boundary_loops"], -1)
        self.assertEqual(nonzero["winding_samples"], -1)
        self.assertEqual(nonzero["cap_area_fraction"], -1.0)

    def test_one_hole_is_the_capped_solid(self):
        import numpy as np

        mesh = open_sphere(40.0)  # one polar hole, a planar ring
        path, closed_path = self.path("open.stl"), self.path("closed.stl")
        write_stl(path, [mesh])
        closed, _ = capped(mesh)
        write_stl(closed_path, [closed])
        stats, voxels = self.run_fill(path)  # no --fill: auto chose winding
        self.assertEqual((stats["mode"], stats["fill"]), ("solid", "winding"))
        self.assertIsNone(stats["fill_requested"])
        self.assertEqual((stats["open_edges"], stats["boundary_loops"]), (24, 1))
        self.assertGreater(stats["cap_area_fraction"], 0.0)
        self.assertLess(stats["cap_area_fraction"], 0.6)  # not a sheet
        # one planar cap: w = 1/2 on it, so w > 1/2 is the capped polyhedron
        reference, reference_voxels = self.run_fill(closed_path, "--fill", "nonzero")
        self.assertEqual(reference["open_edges"], 0)
        self.assertTrue(np.array_equal(voxels, reference_voxels))

    def test_two_holes_against_the_winding_number(self):
        import numpy as np

        mesh = open_sphere(40.0, 140.0)
        path = self.path("open.stl")
        write_stl(path, [mesh])
        stats, voxels = self.run_fill(path)
        self.assertEqual((stats["mode"], stats["fill"]), ("solid", "winding"))
        self.assertEqual((stats["open_edges"], stats["boundary_loops"]), (48, 2))
        self.assertGreater(stats["winding_samples"], 0)  # near the caps
        # each cap sees the other: w > 1/2 is not the cut ball here
        dims, origin, spacing = stats["dims"], stats["origin"], stats["spacing"]
        axes = [origin[a] + spacing[a] * np.arange(dims[a]) for a in range(3)]
        z, y, x = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")
        w = winding_numbers(mesh, np.column_stack([x.ravel(), y.ravel(), z.ravel()]))
        self.assertGreater(np.abs(w - 0.5).min(), 1e-6)  # no ties
        self.assertTrue(np.array_equal(voxels.astype(bool), w > 0.5))
        explicit, explicit_voxels = self.run_fill(path, "--fill", "winding", "--mode", "solid")
        self.assertTrue(np.array_equal(explicit_voxels, voxels))

    def test_open_sphere_volume(self):
        import math

        mesh = open_sphere(40.0)
        path, closed_path = self.path("open.stl"), self.path("closed.stl")
        write_stl(path, [mesh])
        closed, truth = capped(mesh)  # the exact volume of the capped polyhedron
        write_stl(closed_path, [closed])
        # the ball below z = cos(40 deg) in closed form holds the inscribed polyhedron
        h = math.cos(math.radians(40.0))
        ball = 4 * math.pi / 3 - math.pi * (1 - h) ** 2 * (2 + h) / 3
        self.assertLess(truth, ball)
        self.assertLess(ball - truth, 0.03 * ball)
        options = ("--dims", "48", "48", "48", "--backend", "exact", "--stats")
        code, stdout, stderr = slicemap("volume", path, *options)
        self.assertEqual(code, 0, stderr)
        self.assertIn("24 open edges in 1 boundary loops", stderr)
        self.assertIn("winding solid", stderr)
        self.assertIn("NOT guaranteed: open mesh, 24 open edges in 1 boundary loops", stdout)
        result = last_json(stdout)
        self.assertFalse(result["guaranteed"])
        self.assertEqual(
            (result["fill"], result["open_edges"], result["boundary_loops"]), ("winding", 24, 1)
        )
        code, stdout, stderr = slicemap("volume", closed_path, *options)
        self.assertEqual(code, 0, stderr)
        bracket = last_json(stdout)  # the capped polyhedron's guaranteed bracket
        self.assertTrue(bracket["guaranteed"])
        self.assertLessEqual(bracket["lower"], truth)
        self.assertGreaterEqual(bracket["upper"], truth)
        self.assertEqual(result["volume"], bracket["volume"])  # the same voxels
        self.assertLessEqual(abs(result["volume"] - truth), bracket["error_bound"])
        self.assertLess(abs(result["volume"] - truth), 0.02 * truth)
        # parity and nonzero have no solid for it: refused unless --allow-open
        for fill in ("nonzero", "parity"):
            code, stdout, stderr = slicemap("volume", path, *options, "--fill", fill)
            self.assertEqual(code, 1, stderr)
            self.assertIn("open or non-manifold edges", stderr)
            code, stdout, stderr = slicemap(
                "volume", path, *options, "--fill", fill, "--allow-open"
            )
            self.assertEqual(code, 0, stderr)
            self.assertFalse(last_json(stdout)["guaranteed"])
        code, stdout, stderr = slicemap("volume", path, *options, "--grid", "adaptive")
        self.assertEqual(code, 1, stderr)
        self.assertIn("--grid uniform", stderr)
