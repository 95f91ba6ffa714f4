# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Everyday formats in and out, and batch runs.

- Inputs: a real mesh (bunny00) written as legacy .vtk (binary and ASCII),
  .vtu, .vtm (two leaf blocks), .glb and .gltf gives the same voxels as the
  same mesh from .off (or .stl, for the formats that keep float32 points:
  glTF); a hexahedral grid's outer surface gives those of the same box from
  .stl.
- Outputs: .nii, .nii.gz, .mha and .mhd read back by VTK's readers hold the
  exact reference's voxels with its origin and spacing (to float32 where the
  format or VTK's writer keeps float32).
- Batch: `voxelize a.stl b.ply c.obj --output-dir` writes the same volumes
  as separate runs, one JSON line each, skips a bad file (exit status 1),
  refuses colliding outputs and outputs that are inputs before any work.
"""

import json
import os
import unittest

import numpy

import slicemap
from slicemap.arrays import volume_array
from slicemap.formats import read_volume
from slicemap.scenes import read_mesh

from slicemap_test_helpers import TemporaryDirectoryTestCase, run_slicemap, write_mesh

DATA = os.environ.get("SLICEMAP_TEST_DATA", "")
BUNNY = os.path.join(DATA, "meshes", "bunny00.off")
DIMS = (48, 40, 44)


def exact_solid(mesh, bounds):
    """The exact reference's solid occupancy of `mesh` on DIMS voxels in `bounds`."""
    vox = slicemap.vtkSlicemapExactVoxelizer()
    vox.SetInputData(mesh)
    vox.SetDimensions(*DIMS)
    vox.SetModeToSolid()
    vox.SetFillRuleToParity()
    vox.SetModelBounds(*bounds)
    vox.Update()
    return volume_array(vox.GetOutput()).copy()


class TestFormats(TemporaryDirectoryTestCase):
    def setUp(self):
        super().setUp()
        self.bunny = read_mesh(BUNNY)

    def test_inputs_give_the_voxels_of_off_and_stl(self):
        bounds = list(self.bunny.GetBounds())
        bounds = [
            b + (0.03 if i % 2 else -0.03) * (bounds[i | 1] - bounds[i & ~1])
            for i, b in enumerate(bounds)
        ]
        reference = {".off": exact_solid(self.bunny, bounds)}
        write_mesh(self.path("bunny.stl"), self.bunny)
        reference[".stl"] = exact_solid(read_mesh(self.path("bunny.stl")), bounds)
        self.assertGreater(int(reference[".off"].sum()), 10000)
        for name, kind, binary in (
            ("bunny-binary.vtk", ".off", True),
            ("bunny-ascii.vtk", ".off", False),
            ("bunny.vtu", ".off", True),
            ("bunny.vtm", ".off", True),
            ("bunny.glb", ".stl", True),
            ("bunny.gltf", ".stl", True),
        ):
            with self.subTest(name=name):
                write_mesh(self.path(name), self.bunny, binary)
                mesh = read_mesh(self.path(name))
                self.assertEqual(mesh.GetNumberOfPolys(), self.bunny.GetNumberOfPolys(), name)
                voxels = exact_solid(mesh, bounds)
                self.assertTrue(
                    numpy.array_equal(voxels, reference[kind]),
                    f"{name}: {int((voxels != reference[kind]).sum())} voxels differ from {kind}",
                )

    def test_volumetric_grid_by_its_outer_surface(self):
        from vtkmodules.vtkCommonDataModel import vtkImageData
        from vtkmodules.vtkFiltersCore import vtkTriangleFilter
        from vtkmodules.vtkFiltersSources import vtkCubeSource

        box = vtkImageData()  # 4 x 3 x 5 hexahedra spanning [0, 2] x [0, 1.5] x [0, 2.5]
        box.SetDimensions(5, 4, 6)
        box.SetSpacing(0.5, 0.5, 0.5)
        write_mesh(self.path("box.vtu"), box)
        cube = vtkCubeSource()
        cube.SetBounds(0, 2, 0, 1.5, 0, 2.5)
        triangles = vtkTriangleFilter()
        triangles.SetInputConnection(cube.GetOutputPort())
        triangles.Update()
        write_mesh(self.path("box.stl"), triangles.GetOutput())
        # voxel centres off every face plane: no ties between triangulations
        bounds = (-0.13, 2.17, -0.11, 1.63, -0.09, 2.61)
        expected = exact_solid(read_mesh(self.path("box.stl")), bounds)
        self.assertGreater(int(expected.sum()), 1000)
        surface = read_mesh(self.path("box.vtu"))
        self.assertEqual(surface.GetNumberOfPolys(), 2 * 2 * (4 * 3 + 3 * 5 + 4 * 5))
        self.assertTrue(numpy.array_equal(exact_solid(surface, bounds), expected))

    def test_outputs_read_back_by_vtk(self):
        common = [
            BUNNY,
            "--dims",
            *map(str, DIMS),
            "--mode",
            "solid",
            "--backend",
            "exact",
            "--quiet",
        ]
        code, _, stderr = run_slicemap("voxelize", *common, "-o", self.path("ref.vti"))
        self.assertEqual(code, 0, stderr)
        reference = read_volume(self.path("ref.vti"))
        for ext in (".nii", ".nii.gz", ".mha", ".mhd"):
            with self.subTest(ext=ext):
                path = self.path("bunny" + ext)
                code, _, stderr = run_slicemap("voxelize", *common, "-o", path)
                self.assertEqual(code, 0, stderr)
                back = read_volume(path)
                self.assertEqual(back.GetDimensions(), reference.GetDimensions())
                self.assertTrue(numpy.array_equal(volume_array(back), volume_array(reference)))
                # NIfTI keeps float32 geometry, VTK 9.1's MetaImage writer a float32
                # spacing (its origin in full)
                origin = 1e-6 if ext.startswith(".nii") else 1e-12
                for a in range(3):
                    self.assertLess(
                        abs(back.GetOrigin()[a] - reference.GetOrigin()[a]),
                        origin * max(1.0, abs(reference.GetOrigin()[a])),
                    )
                    self.assertLess(
                        abs(back.GetSpacing()[a] - reference.GetSpacing()[a]),
                        1e-6 * reference.GetSpacing()[a],
                    )
        self.assertEqual(
            sorted(os.listdir(self.dir)),
            sorted(
                ["ref.vti", "bunny.nii", "bunny.nii.gz", "bunny.mha", "bunny.mhd", "bunny.zraw"]
            ),
        )

    def test_batch(self):
        names = ("a.stl", "b.ply", "c.obj")
        for name in names:
            write_mesh(self.path(name), self.bunny)
        with open(self.path("broken.ply"), "w") as f:
            f.write("ply\nformat ascii 1.0\nelement vertex 3\n")
        os.mkdir(self.path("out"))
        inputs = [self.path(n) for n in ("a.stl", "broken.ply", "b.ply", "c.obj")]
        code, stdout, stderr = run_slicemap(
            "voxelize",
            *inputs,
            "--output-dir",
            self.path("out"),
            "--format",
            "vdb",
            "--dims",
            "32",
            "32",
            "32",
            "--quiet",
        )
        self.assertEqual(code, 1, stderr)
        self.assertIn(f"slicemap: error: {self.path('broken.ply')}: cannot read it as .ply", stderr)
        self.assertNotIn("Traceback", stderr)
        lines = [json.loads(line) for line in stdout.splitlines()]
        self.assertEqual([line["input"] for line in lines], [inputs[0]] + inputs[2:])
        self.assertEqual(sorted(os.listdir(self.path("out"))), ["a.vdb", "b.vdb", "c.vdb"])
        # the same volume as a run of its own (one context for all changes nothing)
        code, _, stderr = run_slicemap(
            "voxelize",
            self.path("c.obj"),
            "-o",
            self.path("c.vdb"),
            "--dims",
            "32",
            "32",
            "32",
            "--quiet",
        )
        self.assertEqual(code, 0, stderr)
        alone, batch = read_volume(self.path("c.vdb")), read_volume(self.path("out/c.vdb"))
        self.assertTrue(numpy.array_equal(volume_array(alone), volume_array(batch)))
        self.assertEqual(lines[2]["occupied_voxels"], int(volume_array(alone).sum()))
        self.assertEqual(lines[1]["seconds"]["context"] < 0.05, True, lines[1]["seconds"])

    def test_batch_creates_output_dir(self):
        write_mesh(self.path("a.stl"), self.bunny)
        out = self.path(os.path.join("new", "deeper"))
        code, stdout, stderr = run_slicemap(
            "voxelize",
            self.path("a.stl"),
            "--output-dir",
            out,
            "--dims",
            "16",
            "16",
            "16",
            "--quiet",
        )
        self.assertEqual(code, 0, stderr)
        self.assertEqual(os.listdir(out), ["a.vti"])
        self.assertEqual(json.loads(stdout.splitlines()[-1])["output"], os.path.join(out, "a.vti"))

    def test_batch_refusals(self):
        for name in ("a.stl", "a.ply"):
            write_mesh(self.path(name), self.bunny)
        with open(self.path("keep.vti"), "wb") as f:
            f.write(b"an input")
        for args, message in (
            (
                [self.path("a.stl"), self.path("a.ply"), "--output-dir", self.dir],
                "would both be written to",
            ),
            (
                [self.path("keep.vti"), "--output-dir", self.dir],
                "is an input and would be overwritten",
            ),
            (
                [self.path("a.stl"), "--output-dir", self.dir, "-o", self.path("x.vti")],
                "-o and --picture are for a single INPUT",
            ),
            (
                [self.path("a.stl"), self.path("a.ply"), "-o", self.path("x.vti")],
                "2 inputs need --output-dir",
            ),
            ([self.path("a.stl"), "--output-dir", self.dir, "--format", "vts"], "--grid adaptive"),
            ([self.path("a.stl"), "--output-dir", self.path("a.ply")], "a file, not a folder"),
        ):
            with self.subTest(args=args[-2:]):
                code, stdout, stderr = run_slicemap("voxelize", *args)
                self.assertNotEqual(code, 0)
                self.assertIn(message, stderr)
                self.assertEqual(stdout, "")
        self.assertEqual(sorted(os.listdir(self.dir)), ["a.ply", "a.stl", "keep.vti"])
        with open(self.path("keep.vti"), "rb") as f:
            self.assertEqual(f.read(), b"an input")


if __name__ == "__main__":
    unittest.main()
