# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Surface attributes (vtkSlicemapVoxelizerBase::AddAttributeArray) against an
independent brute-force reference written here: for every voxel, the
triangles that touch its closed box (the triangle clipped by the box is not
empty: no separating axes), each one's value (its cell's, or its corners'
interpolated at its closest point to the voxel centre, found by projecting on
its plane, else on its edges), reduced by mean, max, min or clipped-area
weights. Fixed-seed random triangle soups on explicit bounds, a mesh of
polygons and strips (cells split into triangles keep their value) and a real
mesh (elephant.off with a generated point colour and a cell scalar). Voxels a
triangle misses or touches by less than TOLERANCE are near-ties either answer
may take; they are left out of the comparison and counted, so the test
compares almost every voxel. The shell equals the exact backend's
conservative voxels (bit for bit on generic bounds, a superset by near-ties
with the default padding); the arrays are the same in every mode, with both
backends, FuseAxes and streamed pieces; bad input gives clear errors.
"""

import os
import unittest

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkTriangleFilter

from slicemap import vtkSlicemapAutoVoxelizer, vtkSlicemapExactVoxelizer, vtkSlicemapVoxelizer
from slicemap.pipeline import update
from slicemap.scenes import read_mesh

from slicemap_test_helpers import TemporaryDirectoryTestCase, write_mesh
from slicemap_test_helpers import run_slicemap as slicemap

DATA = os.environ.get("SLICEMAP_TEST_DATA", "")
ELEPHANT = os.path.join(DATA, "meshes", "elephant.off")
BUNNY = os.path.join(DATA, "meshes", "bunny00.off")
PARAVIEW_XML = os.path.join(
    os.path.dirname(os.path.abspath(__file__)),
    *[".."] * 4,
    "ParaView",
    "Plugin",
    "SlicemapFilters.xml",
)
TOLERANCE = 1e-9  # relative to the coordinates' scale
FILL = -7.0
REDUCTIONS = ("Mean", "Max", "Min", "Area")


def polydata(points, triangles):
    mesh = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=True))
    mesh.SetPoints(vtk_points)
    cells = vtkCellArray()
    for triangle in triangles:
        cells.InsertNextCell(len(triangle), [int(i) for i in triangle])
    mesh.SetPolys(cells)
    return mesh


def add_array(data, name, values):
    array = numpy_to_vtk(np.ascontiguousarray(values), deep=True)
    array.SetName(name)
    data.AddArray(array)


def random_soup(seed, count=60):
    """`count` random triangles of varied size in [0, 1]^3 with a float point
    vector, an RGB point colour and a cell scalar."""
    rng = np.random.default_rng(seed)
    centres = rng.uniform(0.1, 0.9, (count, 1, 3))
    points = (centres + rng.normal(0.0, 0.12, (count, 3, 3))).reshape(-1, 3)
    mesh = polydata(points, np.arange(3 * count).reshape(-1, 3))
    add_array(mesh.GetPointData(), "Vector", rng.normal(0.0, 1.0, (3 * count, 3)))
    add_array(mesh.GetPointData(), "Colour", rng.integers(0, 256, (3 * count, 3), dtype=np.uint8))
    add_array(mesh.GetCellData(), "Scalar", rng.uniform(-5.0, 5.0, count))
    return mesh


def real_mesh():
    """elephant.off with an RGB colour from its coordinates and a cell scalar
    from its cells' centroid heights."""
    mesh = read_mesh(ELEPHANT)
    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    low, high = points.min(axis=0), points.max(axis=0)
    colour = np.round(255 * (points - low) / (high - low)).astype(np.uint8)
    add_array(mesh.GetPointData(), "Colour", colour)
    triangles = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    add_array(mesh.GetCellData(), "Height", points[triangles][:, :, 2].mean(axis=1))
    return mesh


def voxelize(mesh, names, reduction="Mean", dims=(11, 9, 10), bounds=None, cls=None, **options):
    voxelizer = (cls or vtkSlicemapExactVoxelizer)()
    voxelizer.SetInputData(mesh)
    voxelizer.SetDimensions(*dims)
    if bounds is not None:
        voxelizer.SetModelBounds(*bounds)
    for name in names:
        voxelizer.AddAttributeArray(name)
    getattr(voxelizer, "SetAttributeReductionTo" + reduction)()
    voxelizer.SetAttributeFillValue(FILL)
    for option, value in options.items():
        getattr(voxelizer, "Set" + option)(value)
    update(voxelizer)
    return voxelizer


def image_array(image, name):
    return vtk_to_numpy(image.GetPointData().GetArray(name))


# ---------------------------------------------------------------- reference
def clip(triangle, lo, hi):
    """The polygon of `triangle` inside the closed box [lo, hi] (a list of
    points; empty when they do not touch)."""
    polygon = [np.asarray(p, dtype=np.float64) for p in triangle]
    for axis in range(3):
        for sign, plane in ((1.0, lo[axis]), (-1.0, hi[axis])):
            kept = []
            for i, p in enumerate(polygon):
                q = polygon[(i + 1) % len(polygon)]
                dp, dq = sign * (p[axis] - plane), sign * (q[axis] - plane)
                if dp >= 0:
                    kept.append(p)
                if (dp >= 0) != (dq >= 0):
                    kept.append(p + dp / (dp - dq) * (q - p))
            polygon = kept
            if not polygon:
                return []
    return polygon


def polygon_area(polygon):
    total = np.zeros(3)
    for i in range(1, len(polygon) - 1):
        total += np.cross(polygon[i] - polygon[0], polygon[i + 1] - polygon[0])
    return 0.5 * np.linalg.norm(total)


def closest_weights(triangle, p):
    """Barycentric weights of the point of `triangle` closest to p: the
    projection on its plane when inside, else the closest point of an edge."""
    a, b, c = triangle
    normal = np.cross(b - a, c - a)
    nn = normal @ normal
    if nn > 0:
        q = p - normal * ((p - a) @ normal) / nn
        w0 = np.cross(b - q, c - q) @ normal / nn
        w1 = np.cross(c - q, a - q) @ normal / nn
        if min(w0, w1, 1 - w0 - w1) >= 0:
            return np.array([w0, w1, 1 - w0 - w1])
    best = None
    for i, j in ((0, 1), (1, 2), (2, 0)):
        u, v = triangle[i], triangle[j]
        d = v - u
        t = 0.0 if d @ d == 0 else min(max((p - u) @ d / (d @ d), 0.0), 1.0)
        distance = np.linalg.norm(u + t * d - p)
        if best is None or distance < best[0]:
            weights = np.zeros(3)
            weights[i], weights[j] = 1 - t, t
            best = (distance, weights)
    return best[1]


class Reference:
    """Every voxel's touching triangles, decided with a margin: `sure` (the
    box shrunk by the margin is touched) and `maybe` (the grown box is)."""

    def __init__(self, mesh, voxelizer):
        triangulate = vtkTriangleFilter()
        triangulate.SetInputData(mesh)
        triangulate.PassVertsOff()
        triangulate.PassLinesOff()
        triangulate.Update()
        surface = triangulate.GetOutput()
        self.surface = surface
        self.points = vtk_to_numpy(surface.GetPoints().GetData()).astype(np.float64)
        self.ids = vtk_to_numpy(surface.GetPolys().GetConnectivityArray()).reshape(-1, 3)
        bounds = [0.0] * 6
        voxelizer.GetGridBounds(bounds)
        self.dims = voxelizer.GetResolvedDimensions()
        self.faces = [
            bounds[2 * a]
            + np.arange(self.dims[a] + 1) * ((bounds[2 * a + 1] - bounds[2 * a]) / self.dims[a])
            for a in range(3)
        ]
        scale = max(np.abs(bounds).max(), np.abs(self.points).max())
        self.margin = TOLERANCE * scale
        self.touching = {}  # voxel index (x fastest) -> [(triangle, area)]
        self.near_ties = set()
        for t, ids in enumerate(self.ids):
            self._triangle(t, self.points[ids])

    def _triangle(self, t, triangle):
        lo, hi = triangle.min(axis=0) - self.margin, triangle.max(axis=0) + self.margin
        ranges = [
            range(
                max(np.searchsorted(self.faces[a], lo[a], side="right") - 1, 0),
                min(np.searchsorted(self.faces[a], hi[a], side="left"), self.dims[a]),
            )
            for a in range(3)
        ]
        nx, ny = self.dims[0], self.dims[1]
        for k in ranges[2]:
            for j in ranges[1]:
                for i in ranges[0]:
                    box_lo = np.array([self.faces[0][i], self.faces[1][j], self.faces[2][k]])
                    box_hi = np.array(
                        [self.faces[0][i + 1], self.faces[1][j + 1], self.faces[2][k + 1]]
                    )
                    if not clip(triangle, box_lo - self.margin, box_hi + self.margin):
                        continue
                    voxel = (k * ny + j) * nx + i
                    if not clip(triangle, box_lo + self.margin, box_hi - self.margin):
                        self.near_ties.add(voxel)
                        continue
                    area = polygon_area(clip(triangle, box_lo, box_hi))
                    self.touching.setdefault(voxel, []).append((t, area))

    def centre(self, voxel):
        nx, ny = self.dims[0], self.dims[1]
        index = (voxel % nx, (voxel // nx) % ny, voxel // (nx * ny))
        return np.array(
            [0.5 * (self.faces[a][index[a]] + self.faces[a][index[a] + 1]) for a in range(3)]
        )

    def values(self, name, voxel):
        """The values of array `name` that the triangles touching `voxel` give it."""
        point_array = self.surface.GetPointData().GetArray(name)
        if point_array is None:
            cell_values = vtk_to_numpy(self.surface.GetCellData().GetArray(name))
            return [
                np.atleast_1d(cell_values[t]).astype(np.float64) for t, _ in self.touching[voxel]
            ]
        point_values = vtk_to_numpy(point_array).astype(np.float64).reshape(len(self.points), -1)
        centre = self.centre(voxel)
        result = []
        for t, _ in self.touching[voxel]:
            weights = closest_weights(self.points[self.ids[t]], centre)
            result.append(weights @ point_values[self.ids[t]])
        return result

    def reduce(self, name, voxel, reduction):
        values = np.array(self.values(name, voxel))
        if reduction == "Max":
            return values.max(axis=0)
        if reduction == "Min":
            return values.min(axis=0)
        areas = np.array([area for _, area in self.touching[voxel]])
        if reduction == "Area" and areas.sum() > 0:
            return (areas[:, None] * values).sum(axis=0) / areas.sum()
        return values.mean(axis=0)


class TestAttributes(unittest.TestCase):
    def check_against_reference(self, mesh, names, reduction, **grid):
        voxelizer = voxelize(mesh, names, reduction, **grid)
        reference = Reference(mesh, voxelizer)
        image = voxelizer.GetOutput()
        compared = 0
        for name in names:
            result = image_array(image, name).reshape(image.GetNumberOfPoints(), -1)
            colour = image.GetPointData().GetArray(name).GetDataType() == 3  # VTK_UNSIGNED_CHAR
            for voxel in range(image.GetNumberOfPoints()):
                if voxel in reference.near_ties:
                    continue
                if voxel not in reference.touching:
                    np.testing.assert_array_equal(result[voxel], FILL if not colour else 0)
                    continue
                expected = reference.reduce(name, voxel, reduction)
                if colour:  # rounded: within half a unit
                    self.assertLessEqual(np.abs(result[voxel] - expected).max(), 0.5 + 1e-6)
                else:
                    np.testing.assert_allclose(result[voxel], expected, rtol=2e-5, atol=2e-5)
                compared += 1
        # the comparison is not vacuous: a shell, and near-ties are rare
        self.assertGreater(len(reference.touching), 20)
        self.assertLess(len(reference.near_ties), 0.02 * image.GetNumberOfPoints())
        return compared

    def test_random_soups(self):
        bounds = (-0.13, 1.07, -0.21, 1.11, -0.17, 1.03)
        for seed in range(3):
            mesh = random_soup(seed)
            for reduction in REDUCTIONS:
                with self.subTest(seed=seed, reduction=reduction):
                    self.check_against_reference(
                        mesh, ["Vector", "Colour", "Scalar"], reduction, bounds=bounds
                    )

    def test_real_mesh(self):
        mesh = real_mesh()
        for reduction in REDUCTIONS:
            with self.subTest(reduction=reduction):
                self.check_against_reference(
                    mesh, ["Colour", "Height"], reduction, dims=(14, 9, 12)
                )

    def test_polygons_and_strips_keep_their_cells_value(self):
        """Cells after a vertex and a line: quads, a pentagon and a strip,
        each split into triangles that carry the cell's own value."""
        points = np.array(
            [
                [0, 0, 0],
                [1, 0, 0.1],
                [1, 1, 0.2],
                [0, 1, 0.1],
                [0.5, 1.5, 0.6],
                [0, 0, 1],
                [1, 0, 1.2],
            ]
            + [[0, 0.5, 0.5], [1, 0.5, 0.7], [0, 1, 0.9], [1, 1, 0.8]],
            dtype=np.float64,
        )
        mesh = polydata(points, [[0, 1, 2, 3], [3, 2, 4, 9], [0, 1, 6, 5]])
        strips = vtkCellArray()
        strips.InsertNextCell(4, [7, 8, 9, 10])
        mesh.SetStrips(strips)
        verts, lines = vtkCellArray(), vtkCellArray()
        verts.InsertNextCell(1, [0])
        lines.InsertNextCell(2, [0, 5])
        mesh.SetVerts(verts)
        mesh.SetLines(lines)
        # cells: vertex 0, line 1, polygons 2-4, strip 5
        add_array(mesh.GetCellData(), "CellValue", np.array([100.0, 200.0, 2.0, 3.0, 4.0, 5.0]))
        add_array(mesh.GetPointData(), "Colour", np.arange(33, dtype=np.uint8).reshape(11, 3) * 7)
        reference_mesh = polydata(points, [[0, 1, 2, 3], [3, 2, 4, 9], [0, 1, 6, 5]])
        reference_mesh.SetStrips(strips)
        add_array(reference_mesh.GetCellData(), "CellValue", np.array([2.0, 3.0, 4.0, 5.0]))
        for reduction in ("Max", "Min", "Mean"):
            voxelizer = voxelize(mesh, ["CellValue"], reduction, dims=(7, 8, 6))
            reference = Reference(reference_mesh, voxelizer)
            result = image_array(voxelizer.GetOutput(), "CellValue")
            for voxel in reference.touching:
                if voxel not in reference.near_ties:
                    self.assertAlmostEqual(
                        result[voxel], reference.reduce("CellValue", voxel, reduction)[0], places=5
                    )
            if reduction != "Mean":  # the polygons' and the strip's values, never 100 or 200
                self.assertEqual(set(np.unique(result)) - {FILL}, {2.0, 3.0, 4.0, 5.0})

    def test_shell_is_conservative_mode(self):
        """The voxels that get a value are the exact backend's conservative
        voxels: the same on generic bounds; a superset by near-ties with the
        default padding (the mesh's extreme vertices lie on faces, up to
        rounding), whatever the mode the occupancy is computed in."""
        soup = random_soup(7, 200)
        add_array(soup.GetCellData(), "One", np.ones(200))
        bunny = read_mesh(BUNNY)
        add_array(bunny.GetCellData(), "One", np.ones(bunny.GetNumberOfCells()))
        cases = [
            (soup, dict(dims=(23, 19, 21), bounds=(-0.2, 1.1, -0.15, 1.2, -0.3, 1.05)), True),
            (bunny, dict(dims=(41, 37, 39)), False),
        ]
        for mesh, grid, equal in cases:
            conservative = voxelize(mesh, [], Mode=2, **grid)  # CONSERVATIVE
            occupancy = image_array(conservative.GetOutput(), "Occupancy") == 1
            for mode in (0, 1, 2, 3):  # surface, solid, conservative, auto
                shell = (
                    image_array(voxelize(mesh, ["One"], Mode=mode, **grid).GetOutput(), "One") == 1
                )
                self.assertTrue(np.all(shell[occupancy]), "a conservative voxel without a value")
                if equal:
                    np.testing.assert_array_equal(shell, occupancy)
            extra = np.nonzero(shell & ~occupancy)[0]
            self.assertLess(len(extra), 0.002 * occupancy.sum())
            if len(extra):
                reference = Reference(mesh, conservative)
                self.assertTrue(
                    set(extra) <= reference.near_ties, "an extra voxel that is no near-tie"
                )

    def test_backends_modes_fused_axes_and_pieces(self):
        mesh = real_mesh()
        names = ["Colour", "Height"]
        whole = voxelize(mesh, names, "Area", dims=(24, 16, 20))
        expected = {name: image_array(whole.GetOutput(), name) for name in names}
        variants = {
            "gpu": dict(cls=vtkSlicemapVoxelizer),
            "solid": dict(Mode=1),
            "surface": dict(Mode=0),
            "fused": dict(FuseAxes=1),
            "axis x": dict(SlicingAxis=0),
        }
        for label, options in variants.items():
            with self.subTest(label):
                image = voxelize(mesh, names, "Area", dims=(24, 16, 20), **options).GetOutput()
                for name in names:
                    np.testing.assert_array_equal(image_array(image, name), expected[name])
        # a piece: the same voxels as the whole's sub-box
        piece = voxelize(mesh, [], dims=(24, 16, 20))
        for name in names:
            piece.AddAttributeArray(name)
        piece.SetAttributeReductionToArea()
        piece.SetAttributeFillValue(FILL)
        piece.UpdateExtent((3, 17, 2, 9, 11, 19))
        image = piece.GetOutput()
        self.assertEqual(image.GetExtent(), (3, 17, 2, 9, 11, 19))
        for name in names:
            comps = image.GetPointData().GetArray(name).GetNumberOfComponents()
            whole_box = expected[name].reshape(20, 16, 24, comps)[11:20, 2:10, 3:18]
            np.testing.assert_array_equal(
                image_array(image, name).reshape(whole_box.shape), whole_box
            )

    def test_types_names_and_fill(self):
        mesh = random_soup(3)
        add_array(mesh.GetPointData(), "Rgba", np.full((180, 4), 200, dtype=np.uint8))
        add_array(mesh.GetPointData(), "Grey", np.full(180, 9, dtype=np.uint8))
        add_array(mesh.GetCellData(), "Ids", np.arange(60, dtype=np.int64))
        voxelizer = voxelize(mesh, ["Rgba", "Grey", "Ids", "Vector"])
        voxelizer.SetAttributeFillValue(300.4)  # colours: clamped
        update(voxelizer)
        data = voxelizer.GetOutput().GetPointData()
        kinds = {
            name: (data.GetArray(name).GetDataType(), data.GetArray(name).GetNumberOfComponents())
            for name in ("Rgba", "Grey", "Ids", "Vector")
        }
        self.assertEqual(
            kinds, {"Rgba": (3, 4), "Grey": (10, 1), "Ids": (10, 1), "Vector": (10, 3)}
        )
        occupancy = vtk_to_numpy(data.GetArray("Occupancy"))
        rgba = vtk_to_numpy(data.GetArray("Rgba"))
        self.assertEqual(set(np.unique(rgba)), {200, 255})
        self.assertTrue(
            np.all(vtk_to_numpy(data.GetArray("Grey"))[rgba[:, 0] == 255] == np.float32(300.4))
        )
        self.assertGreater(occupancy.sum(), 0)

    def test_bad_input(self):
        mesh = random_soup(5)
        names = vtkStringArray()
        names.SetName("Names")
        for i in range(60):
            names.InsertNextValue(f"cell {i}")
        mesh.GetCellData().AddArray(names)
        add_array(mesh.GetPointData(), "Occupancy", np.zeros(180))
        cases = {
            "Missing": 'no point or cell array "Missing"; point arrays: Vector, Colour, '
            "Occupancy; cell arrays: Scalar, Names",
            "Names": 'cell array "Names" is a vtkStringArray: only numeric arrays',
            "Occupancy": '"Occupancy" is the output\'s own array',
        }
        for name, message in cases.items():
            with self.subTest(name):
                with self.assertRaisesRegex(RuntimeError, ".*" + message.replace("(", r"\(")):
                    voxelize(mesh, [name])
        # the memory check counts the arrays (800 bytes a voxel here: 800 GB)
        add_array(mesh.GetCellData(), "Wide", np.zeros((60, 200)))
        with self.assertRaisesRegex(RuntimeError, "MiB of memory are available.*attribute arrays"):
            voxelize(mesh, ["Wide"], dims=(1000, 1000, 1000))
        with self.assertRaisesRegex(RuntimeError, "the adaptive grid's voxels are not boxes"):
            voxelize(mesh, ["Vector"], Mode=0, GridType=1)
        # a block without the array: the appended multiblock lacks it; the error
        # names the blocks with and without it
        from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet, vtkMultiBlockDataSet

        other = random_soup(6)
        other.GetPointData().RemoveArray("Colour")
        blocks = vtkMultiBlockDataSet()
        for index, (name, block) in enumerate((("hull", random_soup(5)), ("deck", other))):
            blocks.SetBlock(index, block)
            blocks.GetMetaData(index).Set(vtkCompositeDataSet.NAME(), name)
        with self.assertRaisesRegex(
            RuntimeError,
            "no point or cell array \"Colour\".*'Colour' is on the blocks 'hull' but not on "
            "'deck': the blocks are appended into one surface",
        ):
            voxelize(blocks, ["Colour"])


class TestEntryPoints(TemporaryDirectoryTestCase):
    """slicemap.simple, the command line and ParaView's Voxelize set the same
    attributes as the filter (slicemap.pyvista in TestSlicemapPyVista)."""

    def expected(self, mesh, reduction, fill):
        voxelizer = voxelize(mesh, ["Colour", "Height"], reduction, dims=(20, 14, 16))
        voxelizer.SetAttributeFillValue(fill)
        update(voxelizer)
        return voxelizer.GetOutput()

    def assert_same(self, image, expected):
        for name in ("Occupancy", "Colour", "Height"):
            np.testing.assert_array_equal(image_array(image, name), image_array(expected, name))

    def test_simple(self):
        from slicemap.simple import Fetch, Voxelize

        mesh = real_mesh()
        volume = Voxelize(
            Input=mesh,
            Dimensions=[20, 14, 16],
            Backend="Exact",
            Attributes=["Colour", "Height"],
            AttributeReduction="Max",
            AttributeFill=-1,
        )
        self.assert_same(Fetch(volume), self.expected(mesh, "Max", -1.0))
        with self.assertRaisesRegex(TypeError, "Attributes must name one or more arrays"):
            Voxelize(Input=mesh, Attributes=[])
        with self.assertRaisesRegex(ValueError, "AttributeReduction must be one of"):
            Voxelize(Input=mesh, Attributes="Colour", AttributeReduction="median")

    def test_command_line(self):
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader

        from slicemap.formats import read_volume

        mesh = real_mesh()
        path = self.path("elephant.vtp")
        write_mesh(path, mesh)
        out = self.path("out.vti")
        grid = ["--dims", "20", "14", "16", "--backend", "exact"]
        options = ["--attributes", "Colour,Height", "--attribute-reduction", "area"]
        code, _, stderr = slicemap(
            "voxelize", path, "-o", out, *grid, *options, "--attribute-fill", "2.5"
        )
        self.assertEqual(code, 0, stderr)
        reader = vtkXMLImageDataReader()
        reader.SetFileName(out)
        reader.Update()
        self.assert_same(reader.GetOutput(), self.expected(mesh, "Area", 2.5))
        self.assertEqual(read_volume(out).GetDimensions(), (20, 14, 16))
        # formats without a place for the arrays, a missing array, a block without it
        code, _, stderr = slicemap("voxelize", path, "-o", self.path("out.npy"), *options)
        self.assertEqual(
            (code, "--attributes are written to .vti outputs only" in stderr), (2, True)
        )
        code, _, stderr = slicemap(
            "voxelize", path, "-o", self.path("missing.vti"), "--attributes", "Nope"
        )
        self.assertEqual(code, 1)
        self.assertIn(
            'no point or cell array "Nope"; point arrays: Colour; cell arrays: Height', stderr
        )
        self.assertFalse(os.path.exists(self.path("missing.vti")))
        from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet
        from vtkmodules.vtkFiltersSources import vtkSphereSource
        from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataWriter

        ball = vtkSphereSource()
        ball.SetCenter(mesh.GetCenter())
        ball.Update()
        parts = vtkMultiBlockDataSet()
        parts.SetBlock(0, mesh)
        parts.SetBlock(1, ball.GetOutput())  # without the array
        blocks = self.path("blocks.vtm")
        writer = vtkXMLMultiBlockDataWriter()
        writer.SetFileName(blocks)
        writer.SetInputData(parts)
        writer.Write()
        code, _, stderr = slicemap(
            "voxelize", blocks, "-o", self.path("blocks.vti"), "--attributes", "Colour"
        )
        self.assertEqual(code, 1, stderr)
        self.assertIn('no point or cell array "Colour"', stderr)
        self.assertFalse(os.path.exists(self.path("blocks.vti")))

    def test_paraview_properties(self):
        """Voxelize's attribute properties call the filter's own methods."""
        import xml.etree.ElementTree as ElementTree

        proxy = ElementTree.parse(PARAVIEW_XML).find(".//SourceProxy[@name='Voxelize']")
        voxelizer = vtkSlicemapAutoVoxelizer()
        properties = {p.get("name"): p for p in proxy if p.get("name", "").startswith("Attribute")}
        self.assertEqual(
            set(properties), {"AttributeArrays", "AttributeReduction", "AttributeFillValue"}
        )
        for element in properties.values():
            for command in ("command", "clean_command"):
                if element.get(command):
                    self.assertTrue(hasattr(voxelizer, element.get(command)), element.get(command))
        entries = properties["AttributeReduction"].findall(".//Entry")
        self.assertEqual(
            {e.get("text"): int(e.get("value")) for e in entries},
            {
                "Mean": voxelizer.ATTRIBUTE_MEAN,
                "Max": voxelizer.ATTRIBUTE_MAX,
                "Min": voxelizer.ATTRIBUTE_MIN,
                "Area": voxelizer.ATTRIBUTE_AREA,
            },
        )


if __name__ == "__main__":
    unittest.main()
