# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""The signed distance (GenerateSignedDistance) through both backends and the
entry points: the GPU backend (llvmpipe under Xvfb) gives the exact backend's
distances off ties (the magnitudes bit for bit; the signs where the two
Occupancy volumes agree, the others within a hundredth of a voxel of the
surface), each sign Occupancy's; an open mesh takes the winding solid's sign;
the command line writes the distance to .vti (beside Occupancy), .npy, .raw
(its sidecar naming it), .nii.gz and .mha (float32) with --band K and all,
its --stats naming the band; slicemap.simple, ParaView's properties; bad
options refused before any work (exit status 2, or an error naming the
problem) with no file written. The values against CGAL's AABB tree:
TestSlicemapSignedDistance.cxx.
"""

import json
import math
import os
import unittest
import xml.etree.ElementTree as ElementTree

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import reference

from slicemap import vtkSlicemapAutoVoxelizer, vtkSlicemapExactVoxelizer, vtkSlicemapVoxelizer
from slicemap.pipeline import update
from slicemap.scenes import read_mesh

from slicemap_test_helpers import TemporaryDirectoryTestCase
from slicemap_test_helpers import run_slicemap as slicemap

DATA = os.environ.get("SLICEMAP_TEST_DATA", "")
BUNNY = os.path.join(DATA, "meshes", "bunny00.off")
ELEPHANT = os.path.join(DATA, "meshes", "elephant.off")
PARAVIEW_XML = os.path.join(
    os.path.dirname(os.path.abspath(__file__)),
    *[".."] * 4,
    "ParaView",
    "Plugin",
    "SlicemapFilters.xml",
)


def voxelize(mesh, cls=vtkSlicemapExactVoxelizer, dims=(40, 38, 36), band=3.0, **options):
    voxelizer = cls()
    voxelizer.SetInputData(mesh)
    voxelizer.SetDimensions(*dims)
    voxelizer.GenerateSignedDistanceOn()
    voxelizer.SetDistanceBand(band)
    for option, value in options.items():
        getattr(voxelizer, "Set" + option)(value)
    update(voxelizer)
    return voxelizer


def arrays(image):
    data = image.GetPointData()
    return vtk_to_numpy(data.GetArray("Occupancy")), vtk_to_numpy(data.GetArray("SignedDistance"))


class TestBackends(unittest.TestCase):
    def test_gpu_equals_exact_off_ties(self):
        for path in (BUNNY, ELEPHANT):
            mesh = read_mesh(path)
            for axis in (0, 2):
                with self.subTest(mesh=os.path.basename(path), axis=axis):
                    exact = voxelize(mesh, SlicingAxis=axis)
                    gpu = voxelize(mesh, vtkSlicemapVoxelizer, SlicingAxis=axis)
                    h = max(exact.GetOutput().GetSpacing())
                    occupancy, distance = arrays(exact.GetOutput())
                    gpu_occupancy, gpu_distance = arrays(gpu.GetOutput())
                    for o, d in ((occupancy, distance), (gpu_occupancy, gpu_distance)):
                        np.testing.assert_array_equal(np.signbit(d), o == 1)
                    np.testing.assert_array_equal(np.abs(distance), np.abs(gpu_distance))
                    ties = occupancy != gpu_occupancy
                    self.assertLess(ties.sum(), 1e-3 * ties.size)
                    self.assertTrue(np.all(np.abs(distance[ties]) < 0.01 * h))
                    self.assertEqual(exact.GetNumberOfBandVoxels(), gpu.GetNumberOfBandVoxels())
                    self.assertGreater(exact.GetStageSeconds("distance"), 0.0)

    def test_open_mesh_takes_the_winding_sign(self):
        """A mesh with holes (1% of bunny00's triangles removed): Mode Auto's
        winding solid gives the sign; the magnitudes are those to the
        remaining triangles."""
        from vtkmodules.vtkCommonDataModel import vtkPolyData

        mesh = read_mesh(BUNNY)
        polys = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
        keep = np.random.default_rng(3).random(len(polys)) > 0.01
        from vtkmodules.util.numpy_support import numpy_to_vtkIdTypeArray
        from vtkmodules.vtkCommonDataModel import vtkCellArray

        cells = vtkCellArray()
        kept = np.ascontiguousarray(polys[keep].ravel(), dtype=np.int64)
        offsets = np.arange(0, len(kept) + 1, 3, dtype=np.int64)
        cells.SetData(
            numpy_to_vtkIdTypeArray(offsets, deep=True), numpy_to_vtkIdTypeArray(kept, deep=True)
        )
        damaged = vtkPolyData()
        damaged.SetPoints(mesh.GetPoints())
        damaged.SetPolys(cells)
        voxelizer = voxelize(damaged, Mode=3)  # auto: the winding rule
        self.assertEqual(voxelizer.GetResolvedFillRuleAsString(), "Winding")
        occupancy, distance = arrays(voxelizer.GetOutput())
        np.testing.assert_array_equal(np.signbit(distance), occupancy == 1)
        self.assertGreater(occupancy.sum(), 1000)

    def test_bad_options(self):
        mesh = read_mesh(BUNNY)
        cases = [
            (dict(band=0.0), "DistanceBand is 0 voxels"),
            (dict(band=-1.0), "DistanceBand is -1 voxels"),
            (dict(band=math.nan), "DistanceBand is nan voxels"),
            (dict(band=500.0), "at most the grid's diagonal"),
            (dict(Mode=0), "set Mode Solid"),
            (dict(Mode=2), "set Mode Solid"),
            (dict(Mode=1, GridType=1), "the adaptive grid"),
            (dict(LabelSource=3), "label volumes"),
        ]
        for options, message in cases:
            with self.subTest(**{k: str(v) for k, v in options.items()}):
                with self.assertRaisesRegex(RuntimeError, message):
                    voxelize(mesh, **options)
        # the memory check counts the distance (5 bytes a voxel more: 5 TB)
        with self.assertRaisesRegex(RuntimeError, "MiB of memory are available.*signed distance"):
            voxelize(mesh, dims=(10000, 10000, 10000))


class TestEntryPoints(TemporaryDirectoryTestCase):
    def expected(self, band=3.0):
        return voxelize(read_mesh(BUNNY), dims=(30, 29, 24), band=band).GetOutput()

    def test_command_line(self):
        from vtkmodules.vtkIOImage import vtkMetaImageReader, vtkNIFTIImageReader
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader

        grid = ["--dims", "30", "29", "24", "--backend", "exact"]
        expected = self.expected(2.0)
        occupancy, distance = arrays(expected)
        shape = expected.GetDimensions()
        for name in ("out.vti", "out.npy", "out.raw", "out.nii.gz", "out.mha"):
            with self.subTest(name):
                out = self.path(name)
                code, stdout, stderr = slicemap(
                    "voxelize", BUNNY, "-o", out, *grid, "--distance", "--band", "2", "--stats"
                )
                self.assertEqual(code, 0, stderr)
                stats = json.loads(stdout.splitlines()[-1])
                self.assertEqual(stats["distance_band"], 2.0)
                self.assertEqual(
                    stats["band_voxels"],
                    int((np.abs(distance) < 2 * max(expected.GetSpacing())).sum()),
                )
                self.assertIn("distance", stats["seconds"])
                if name.endswith(".vti"):
                    reader = vtkXMLImageDataReader()
                elif name.endswith(".nii.gz"):
                    reader = vtkNIFTIImageReader()
                elif name.endswith(".mha"):
                    reader = vtkMetaImageReader()
                else:
                    reader = None
                if reader is not None:
                    reader.SetFileName(out)
                    reader.Update()
                    data = reader.GetOutput().GetPointData()
                    written = data.GetArray("SignedDistance") or data.GetScalars()
                    np.testing.assert_array_equal(vtk_to_numpy(written).ravel(), distance)
                    if name.endswith(".vti"):
                        np.testing.assert_array_equal(
                            vtk_to_numpy(data.GetArray("Occupancy")), occupancy
                        )
                elif name.endswith(".npy"):
                    array = np.load(out)
                    self.assertEqual((array.dtype, array.shape), (np.float32, shape))
                    np.testing.assert_array_equal(array.ravel(order="F"), distance)
                else:
                    with open(out + ".json") as stream:
                        info = json.load(stream)
                    self.assertEqual((info["array"], info["dtype"]), ("SignedDistance", "<f4"))
                    np.testing.assert_array_equal(np.fromfile(out, "<f4"), distance)

    def test_level_set(self):
        """-o out.vdb --distance: an OpenVDB level set built tile by tile, its
        background the band's K h, the dense distances in the band; OpenVDB's
        own mesher (pyopenvdb's convertToPolygons, volumeToMesh) gives back a
        surface within a voxel of the mesh."""
        from vtkmodules.vtkCommonDataModel import vtkCellLocator

        try:
            import pyopenvdb
        except ImportError:
            self.skipTest("pyopenvdb (Debian's python3-openvdb) is not installed")
        mesh = read_mesh(BUNNY)
        bounds = mesh.GetBounds()
        side = 1.1 * max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
        cube = []
        for a in range(3):
            middle = (bounds[2 * a] + bounds[2 * a + 1]) / 2
            cube += [str(middle - side / 2), str(middle + side / 2)]
        out = self.path("bunny.vdb")
        code, _, stderr = slicemap(
            "voxelize", BUNNY, "-o", out, "--dims", "48", "48", "48", "--bounds", *cube,
            "--backend", "exact", "--distance", "--band", "3",
        )  # fmt: skip
        self.assertEqual(code, 0, stderr)
        self.assertNotIn("not cubes", stderr)
        grid = pyopenvdb.read(out, "SignedDistance")
        self.assertEqual(grid.gridClass, pyopenvdb.GridClass.LEVEL_SET)
        h = side / 48
        self.assertAlmostEqual(grid.background / h, 3.0, 5)
        points, _, _ = grid.convertToPolygons(0.0)
        self.assertGreater(len(points), 1000)
        locator = vtkCellLocator()
        locator.SetDataSet(mesh)
        locator.BuildLocator()
        closest, cell, sub, dist2 = [0.0, 0.0, 0.0], reference(0), reference(0), reference(0.0)
        far = 0.0
        for p in points[:: max(1, len(points) // 2000)]:
            locator.FindClosestPoint([float(x) for x in p], closest, cell, sub, dist2)
            far = max(far, math.sqrt(dist2.get()))
        self.assertLess(far, h, f"the level set's mesh is {far / h:.2f} voxels from the mesh")

    def test_command_line_whole_grid(self):
        out = self.path("all.npy")
        code, stdout, stderr = slicemap(
            "voxelize",
            BUNNY,
            "-o",
            out,
            "--dims",
            "30",
            "29",
            "24",
            "--backend",
            "exact",
            "--distance",
            "--band",
            "all",
            "--stats",
        )
        self.assertEqual(code, 0, stderr)
        stats = json.loads(stdout.splitlines()[-1])
        self.assertEqual((stats["distance_band"], stats["band_voxels"]), ("all", 30 * 29 * 24))
        array = np.load(out)
        self.assertTrue(np.all(np.isfinite(array)))
        self.assertGreater(np.abs(array).max(), 5 * stats["spacing"][0])

    def test_command_line_refusals(self):
        cases = [
            (["--band", "2"], "--band is the signed distance's half-width: it needs --distance"),
            (["--distance", "--band", "0"], "--band 0.0 must be > 0 voxels"),
            (["--distance", "--band", "-3"], "--band -3.0 must be > 0 voxels"),
            (["--distance", "--band", "nan"], "--band nan must be > 0 voxels"),
            (["--distance", "--band", "wide"], "could not convert"),
            (["--distance", "--mode", "surface"], "a distance needs a sign"),
            (["--distance", "--mode", "conservative"], "a distance needs a sign"),
            (["--distance", "--label-by", "component"], "label volumes have no one solid"),
        ]
        for options, message in cases:
            with self.subTest(options=options):
                out = self.path("refused.vti")
                code, _, stderr = slicemap("voxelize", BUNNY, "-o", out, *options)
                self.assertEqual(code, 2, stderr)
                self.assertIn(message, stderr)
                self.assertFalse(os.path.exists(out))
        code, _, stderr = slicemap(
            "voxelize", BUNNY, "-o", self.path("out.vdb"), "--distance", "--band", "all"
        )
        self.assertEqual(code, 2)
        self.assertIn("a level set is a narrow band, not --band all", stderr)
        code, _, stderr = slicemap(
            "voxelize", BUNNY, "-o", self.path("out.vts"), "--grid", "adaptive", "--distance"
        )
        self.assertEqual(code, 2)
        self.assertIn("not --grid adaptive", stderr)

    def test_simple(self):
        from slicemap.simple import Fetch, Voxelize

        volume = Voxelize(
            Input=BUNNY,
            Dimensions=[30, 29, 24],
            Backend="Exact",
            SignedDistance=True,
            DistanceBand=2,
        )
        image = Fetch(volume)
        np.testing.assert_array_equal(arrays(image)[1], arrays(self.expected(2.0))[1])
        with self.assertRaisesRegex(ValueError, "DistanceBand 0 must be > 0 voxels"):
            Voxelize(Input=BUNNY, SignedDistance=True, DistanceBand=0)
        with self.assertRaisesRegex(ValueError, "DistanceBand is the signed distance's"):
            Voxelize(Input=BUNNY, DistanceBand=2)
        with self.assertRaisesRegex(ValueError, "SignedDistance: a distance needs a sign"):
            Voxelize(Input=BUNNY, Mode="Surface", SignedDistance=True)
        whole = Fetch(
            Voxelize(Input=BUNNY, Dimensions=[12, 12, 12], SignedDistance=True, DistanceBand="all")
        )
        self.assertTrue(np.all(np.isfinite(arrays(whole)[1])))

    def test_paraview_properties(self):
        """Voxelize's distance properties call the filter's own methods."""
        proxy = ElementTree.parse(PARAVIEW_XML).find(".//SourceProxy[@name='Voxelize']")
        voxelizer = vtkSlicemapAutoVoxelizer()
        names = {"GenerateSignedDistance", "DistanceBand"}
        properties = {p.get("name"): p for p in proxy if p.get("name") in names}
        self.assertEqual(set(properties), names)
        for element in properties.values():
            self.assertTrue(hasattr(voxelizer, element.get("command")), element.get("command"))
        self.assertEqual(
            float(properties["DistanceBand"].get("default_values")), voxelizer.GetDistanceBand()
        )


if __name__ == "__main__":
    unittest.main()
