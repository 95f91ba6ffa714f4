# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Volume fractions (GenerateVolumeFraction) through every entry point: the
GPU and the exact backend give the same array bit for bit (the fractions do
not depend on the backend), with FuseAxes and another slicing axis too;
the command line's --fraction writes the fractions into .vti (beside
Occupancy), .npy, .raw, .nii.gz and .mha, and --stats prints the volume from
the fractions beside the voxel count's and vtkMassProperties'; slicemap.simple
(VolumeFraction=True) and ParaView's Voxelize property call the same filter;
with labels (the bunny and an overlapping sphere as blocks, or as two INPUT
files) both backends give the same Labels and fractions, the command line
writes them into .vti with each part's exact volume in the table and --stats;
bad input (surface mode, the adaptive grid, labels into a one-array format or
.vdb, an open mesh, a non-bool) is refused with an error naming it and writes
nothing. The numerical checks (volumes to 1e-9, clips, ties, unions, each
label's own fractions) are the C++ tests' (TestSlicemapVolumeFraction,
TestSlicemapUnionVolume).
"""

import json
import os
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkMassProperties

import slicemap
import slicemap.simple
from slicemap import vtkSlicemapExactVoxelizer, vtkSlicemapVoxelizer
from slicemap.formats import read_volume
from slicemap.scenes import read_mesh

from slicemap_test_helpers import TemporaryDirectoryTestCase
from slicemap_test_helpers import run_slicemap as slicemap_cli

DATA = os.environ.get("SLICEMAP_TEST_DATA", "")
BUNNY = os.path.join(DATA, "meshes", "bunny00.off")
HOLES = os.path.join(DATA, "meshes", "holes.off")
PARAVIEW_XML = os.path.join(
    os.path.dirname(os.path.abspath(__file__)),
    *[".."] * 4,
    "ParaView",
    "Plugin",
    "SlicemapFilters.xml",
)


def fractions(voxelizer):
    return vtk_to_numpy(voxelizer.GetOutput().GetPointData().GetArray("VolumeFraction"))


def mass_volume(mesh):
    mass = vtkMassProperties()
    mass.SetInputData(mesh)
    mass.Update()
    return mass.GetVolume()


def overlapping_sphere(mesh):
    """A sphere overlapping `mesh` on its +x side (a closed vtkPolyData)."""
    from vtkmodules.vtkFiltersCore import vtkTriangleFilter
    from vtkmodules.vtkFiltersSources import vtkSphereSource

    b = mesh.GetBounds()
    size = b[1] - b[0]
    sphere = vtkSphereSource()
    sphere.SetCenter(b[1] - 0.2 * size, 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]))
    sphere.SetRadius(0.35 * size)
    sphere.SetThetaResolution(24)
    sphere.SetPhiResolution(18)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(sphere.GetOutputPort())
    triangles.Update()
    return triangles.GetOutput()


class VolumeFractionTest(TemporaryDirectoryTestCase):
    @classmethod
    def setUpClass(cls):
        cls.bunny = read_mesh(BUNNY)
        cls.sphere = overlapping_sphere(cls.bunny)

    def run_voxelizer(self, cls, dims=(40, 38, 36), axis=2, fuse=False):
        voxelizer = cls()
        voxelizer.SetInputData(self.bunny)
        voxelizer.SetDimensions(*dims)
        voxelizer.SetModeToSolid()
        voxelizer.SetSlicingAxis(axis)
        voxelizer.SetFuseAxes(fuse)
        voxelizer.GenerateVolumeFractionOn()
        voxelizer.Update()
        return voxelizer

    def test_backends_identical(self):
        exact = self.run_voxelizer(vtkSlicemapExactVoxelizer)
        want = fractions(exact)
        self.assertEqual(want.dtype, np.float32)
        self.assertGreater(int(((want > 0) & (want < 1)).sum()), 1000)
        for axis, fuse in ((2, False), (0, False), (2, True)):
            gpu = self.run_voxelizer(vtkSlicemapVoxelizer, axis=axis, fuse=fuse)
            self.assertTrue(np.array_equal(fractions(gpu), want), (axis, fuse))
            self.assertEqual(gpu.GetFractionVolume(), exact.GetFractionVolume())

    def test_labels_backends_identical(self):
        """Blocks as labels: the same Labels and VolumeFraction from both
        backends, and each part's exact volume in LabelFractionVolumes."""
        from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet

        blocks = vtkMultiBlockDataSet()
        blocks.SetBlock(0, self.bunny)
        blocks.SetBlock(1, self.sphere)
        outputs = []
        for cls in (vtkSlicemapExactVoxelizer, vtkSlicemapVoxelizer):
            voxelizer = cls()
            voxelizer.SetInputData(blocks)
            voxelizer.SetDimensions(40, 38, 36)
            voxelizer.SetModeToSolid()
            voxelizer.SetLabelSourceToBlocks()
            voxelizer.GenerateVolumeFractionOn()
            voxelizer.Update()
            outputs.append(voxelizer)
        data = [v.GetOutput().GetPointData() for v in outputs]
        labels = [vtk_to_numpy(d.GetArray("Labels")) for d in data]
        got = [vtk_to_numpy(d.GetArray("VolumeFraction")) for d in data]
        self.assertTrue(np.array_equal(labels[0], labels[1]))
        self.assertTrue(np.array_equal(got[0], got[1]))
        self.assertEqual(outputs[0].GetFractionVolume(), outputs[1].GetFractionVolume())
        self.assertGreater(outputs[0].GetNumberOfContestedVoxels(), 0)
        self.assertTrue(((got[0] >= 0) & (got[0] <= 1)).all())
        volumes = outputs[0].GetOutput().GetFieldData().GetArray("LabelFractionVolumes")
        for block, mesh in enumerate((self.bunny, self.sphere)):
            self.assertAlmostEqual(volumes.GetTuple1(block) / mass_volume(mesh), 1.0, 9)

    def test_labels_command_line(self):
        """--labels over two INPUT files with --fraction into .vti: the
        fractions beside Labels, each part's volume in the table and --stats."""
        from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

        sphere = self.path("sphere.vtp")
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(sphere)
        writer.SetInputData(self.sphere)
        writer.Write()
        code, stdout, stderr = slicemap_cli(
            "voxelize", BUNNY, sphere, "--labels", "-o", self.path("l.vti"),
            "--dims", "32", "32", "32", "--mode", "solid", "--backend", "exact",
            "--fraction", "--stats", "--quiet",
        )  # fmt: skip
        self.assertEqual(code, 0, stderr)
        stats = json.loads(stdout.splitlines()[-1])
        for entry, mesh in zip(stats["labels"], (self.bunny, self.sphere)):
            self.assertAlmostEqual(entry["fraction_volume"] / mass_volume(mesh), 1.0, 9)
        image = read_volume(self.path("l.vti"))
        data = image.GetPointData()
        self.assertEqual(data.GetScalars().GetName(), "Labels")
        got = vtk_to_numpy(data.GetArray("VolumeFraction"))
        labels = vtk_to_numpy(data.GetArray("Labels"))
        self.assertTrue(((got >= 0) & (got <= 1)).all())
        self.assertTrue((got[labels > 0] > 0).all())
        self.assertGreater(int(((labels == 0) & (got > 0)).sum()), 0)  # the whole's shell
        self.assertAlmostEqual(
            stats["fraction_volume"],
            float(got.astype(float).sum()) * np.prod(image.GetSpacing()),
            5,
        )

    def test_command_line_formats(self):
        outputs = ("b.vti", "b.npy", "b.raw", "b.nii.gz", "b.mha")
        exact = self.run_voxelizer(vtkSlicemapExactVoxelizer, dims=(24, 24, 24))
        want = fractions(exact).reshape((24, 24, 24), order="C")  # z, y, x
        for name in outputs:
            code, stdout, stderr = slicemap_cli(
                "voxelize", BUNNY, "-o", self.path(name), "--dims", "24", "24", "24",
                "--mode", "solid", "--backend", "exact", "--fraction", "--stats", "--quiet",
            )  # fmt: skip
            self.assertEqual(code, 0, stderr)
            stats = json.loads(stdout.splitlines()[-1])
            self.assertAlmostEqual(stats["fraction_volume"] / stats["mesh_volume"], 1.0, 9)
            self.assertGreater(abs(stats["voxel_volume"] / stats["mesh_volume"] - 1.0), 1e-5)
            self.assertIn("fraction", stats["seconds"])
            if name.endswith(".npy"):
                got = np.load(self.path(name))  # (nx, ny, nz)
                self.assertTrue(np.array_equal(got.transpose(2, 1, 0), want))
                continue
            image = read_volume(self.path(name))
            data = image.GetPointData()
            array = data.GetArray("VolumeFraction") if name.endswith(".vti") else data.GetScalars()
            self.assertEqual(array.GetDataTypeAsString(), "float", name)
            got = vtk_to_numpy(array).reshape((24, 24, 24))
            self.assertTrue(np.array_equal(got, want), name)
            if name.endswith(".vti"):  # Occupancy stays the active scalars
                self.assertEqual(data.GetScalars().GetName(), "Occupancy")

    def test_simple_and_paraview(self):
        import xml.etree.ElementTree as ElementTree

        voxelizer = slicemap.simple.Voxelize(
            Input=self.bunny, Dimensions=[20, 20, 20], Backend="Exact", VolumeFraction=True
        )
        voxelizer.Update()
        volume = voxelizer.GetFractionVolume()
        self.assertAlmostEqual(volume / mass_volume(self.bunny), 1.0, 9)
        with self.assertRaisesRegex(TypeError, "VolumeFraction must be True or False"):
            slicemap.simple.Voxelize(Input=self.bunny, VolumeFraction="on")
        proxy = ElementTree.parse(PARAVIEW_XML).find(".//SourceProxy[@name='Voxelize']")
        element = proxy.find("IntVectorProperty[@name='GenerateVolumeFraction']")
        self.assertIsNotNone(element)
        self.assertTrue(hasattr(voxelizer, element.get("command")))

    def test_fog_grid(self):
        """-o out.vdb --fraction: a fog grid of the fractions, built tile by
        tile, the dense array's voxels and values."""
        from slicemap.formats import read_volume

        grid = ["--dims", "30", "29", "24", "--backend", "exact"]
        code, _, stderr = slicemap_cli(
            "voxelize", BUNNY, "-o", self.path("f.vdb"), *grid, "--fraction"
        )
        self.assertEqual(code, 0, stderr)
        code, _, stderr = slicemap_cli(
            "voxelize", BUNNY, "-o", self.path("f.vti"), *grid, "--fraction"
        )
        self.assertEqual(code, 0, stderr)
        back = read_volume(self.path("f.vdb"))
        dense = read_volume(self.path("f.vti")).GetPointData().GetArray("VolumeFraction")
        self.assertEqual(back.GetPointData().GetScalars().GetName(), "VolumeFraction")
        np.testing.assert_allclose(
            vtk_to_numpy(back.GetPointData().GetScalars()), vtk_to_numpy(dense), atol=1e-12
        )

    def test_refusals(self):
        cases = (
            (("--mode", "surface"), "needs --mode solid or auto"),
            (("--grid", "adaptive", "-o", self.path("a.vts")), "needs --grid uniform"),
            (("--label-by", "component", "-o", self.path("c.nii")), "the labels are two arrays"),
            (("--label-by", "component", "-o", self.path("c.vdb")), "the labels are two arrays"),
            (("-o", self.path("b.npy"), "--distance"), "two arrays, and this format holds one"),
        )
        for options, message in cases:
            output = [] if "-o" in options else ["-o", self.path("b.vti")]
            code, _, stderr = slicemap_cli("voxelize", BUNNY, *output, *options, "--fraction")
            self.assertEqual(code, 2, stderr)
            self.assertIn(message, stderr)
        # the filter itself: labels and fractions into a tile sink (a .vdb from tiles)
        from slicemap.pipeline import update
        from slicemap.vtkIOSlicemapOpenVDB import vtkSlicemapOpenVDBWriter

        voxelizer = vtkSlicemapExactVoxelizer()
        voxelizer.SetInputData(self.bunny)
        voxelizer.SetDimensions(24, 24, 24)
        voxelizer.SetLabelSourceToComponents()
        voxelizer.GenerateVolumeFractionOn()
        writer = vtkSlicemapOpenVDBWriter()
        writer.SetFileName(os.path.join(self.dir, "t.vdb"))
        writer.SetGridTypeToLabels()
        writer.SetInputConnection(voxelizer.GetOutputPort())
        with self.assertRaisesRegex(RuntimeError, "with labels needs a dense output"):
            update(writer, run=writer.Write)
        code, _, stderr = slicemap_cli(
            "voxelize", HOLES, "-o", self.path("h.nii"), "--mode", "solid", "--fraction"
        )
        self.assertEqual(code, 1, stderr)
        self.assertIn("needs a closed mesh", stderr)
        self.assertEqual(os.listdir(self.dir), [])


if __name__ == "__main__":
    unittest.main()
