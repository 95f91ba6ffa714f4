# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""The wrapped filters from Debian's Python: import next to vtk, voxelize, compare with exact."""

import unittest

import vtk  # noqa: F401  (the package must coexist with the full vtk import)
from vtkmodules.util.numpy_support import vtk_to_numpy

import slicemap

from slicemap_testing import assert_doctests_pass


def sphere_mesh():
    source = vtk.vtkSphereSource()
    source.SetThetaResolution(48)
    source.SetPhiResolution(24)
    source.SetRadius(1.0)
    source.Update()
    return source.GetOutput()


class TestSlicemapPython(unittest.TestCase):
    def test_solid_sphere_matches_exact(self):
        mesh = sphere_mesh()
        results = {}
        for name, cls in (
            ("gpu", slicemap.vtkSlicemapVoxelizer),
            ("exact", slicemap.vtkSlicemapExactVoxelizer),
        ):
            f = cls()
            f.SetInputData(mesh)
            f.SetDimensions(40, 41, 42)
            f.SetModelBounds(-1.1, 1.1, -1.1, 1.1, -1.1, 1.1)
            f.SetModeToSolid()
            f.SetFillRuleToParity()
            f.Update()
            image = f.GetOutput()
            self.assertEqual(image.GetDimensions(), (40, 41, 42))
            # voxel centers: origin = xmin + spacing / 2
            self.assertAlmostEqual(image.GetSpacing()[0], 2.2 / 40)
            self.assertAlmostEqual(image.GetOrigin()[0], -1.1 + 1.1 / 40)
            results[name] = vtk_to_numpy(image.GetPointData().GetArray("Occupancy"))
        differ = int((results["gpu"] != results["exact"]).sum())
        occupied = int(results["exact"].sum())
        # the inscribed polyhedron of a unit sphere fills most of the 4/3 pi volume
        volume = occupied * (2.2 / 40) * (2.2 / 41) * (2.2 / 42)
        self.assertGreater(volume, 3.9)
        self.assertLess(volume, 4.19)
        self.assertLessEqual(differ, occupied // 2000, f"{differ} voxels differ")

    def test_package_examples(self):
        assert_doctests_pass(self, slicemap)

    def test_packed_output(self):
        f = slicemap.vtkSlicemapVoxelizer()
        f.SetInputData(sphere_mesh())
        f.SetDimensions(16, 16, 70)
        f.SetModeToSurface()
        f.GeneratePackedSlicemapOn()
        f.Update()
        packed = f.GetPackedOutput()
        self.assertEqual(packed.GetDimensions(), (16, 16, 3))
        words = vtk_to_numpy(packed.GetPointData().GetArray("Slicemap"))
        bits = sum(bin(int(w)).count("1") for w in words)
        self.assertEqual(bits, f.GetNumberOfOccupiedVoxels())
        occupancy = vtk_to_numpy(f.GetOutput().GetPointData().GetArray("Occupancy"))
        self.assertEqual(int(occupancy.sum()), bits)


if __name__ == "__main__":
    unittest.main()
