# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Volume fractions (GenerateVolumeFraction) through every entry point: the
GPU and the exact backend give the same array bit for bit (the fractions do
not depend on the backend), with FuseAxes and another slicing axis too;
the command line's --fraction writes the fractions into .vti (beside
Occupancy), .npy, .raw, .nii.gz and .mha, and --stats prints the volume from
the fractions beside the voxel count's and vtkMassProperties'; slicemap.simple
(VolumeFraction=True) and ParaView's Voxelize property call the same filter;
bad input (surface mode, the adaptive grid, labels, .vdb, an open mesh, a
non-bool) is refused with an error naming it and writes nothing. The
numerical checks (volumes to 1e-9, clips, ties, unions) are the C++ tests'
(TestSlicemapVolumeFraction, TestSlicemapUnionVolume).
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


class VolumeFractionTest(TemporaryDirectoryTestCase):
    @classmethod
    def setUpClass(cls):
        cls.bunny = read_mesh(BUNNY)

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
            (("--label-by", "component"), "per label"),
            (("-o", self.path("b.npy"), "--distance"), "two arrays, and this format holds one"),
        )
        for options, message in cases:
            output = [] if "-o" in options else ["-o", self.path("b.vti")]
            code, _, stderr = slicemap_cli("voxelize", BUNNY, *output, *options, "--fraction")
            self.assertEqual(code, 2, stderr)
            self.assertIn(message, stderr)
        code, _, stderr = slicemap_cli(
            "voxelize", HOLES, "-o", self.path("h.nii"), "--mode", "solid", "--fraction"
        )
        self.assertEqual(code, 1, stderr)
        self.assertIn("needs a closed mesh", stderr)
        self.assertEqual(os.listdir(self.dir), [])


if __name__ == "__main__":
    unittest.main()
