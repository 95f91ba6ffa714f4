# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""The command line's label volumes (issue 25): `slicemap voxelize a.stl
b.stl c.stl --labels -o out.nii.gz`, --labels on one .vtm, --label-array,
--label-by component and --overlap, against the exact reference of each part
alone on the same grid with the overlap policy applied here (numpy); the
--stats table; usage errors (exit status 2 before any file is read); a
sidecar that would replace the user's file, a missing array and a priority
list naming no label (exit status 1, no file written).
"""

import colorsys
import json
import os
import unittest

import numpy
import vtk

import slicemap
from slicemap.arrays import volume_array
from slicemap.formats import label_table, read_volume

from slicemap_test_helpers import TemporaryDirectoryTestCase, run_slicemap, write_mesh

DIMS = (37, 29, 23)
BOUNDS = (-2.3, 2.2, -1.15, 1.1, -1.05, 1.0)
# Three overlapping balls, not in the order of their sizes, and a small one apart.
BALLS = (("ribs", (-0.6, 0.2, -0.1), 0.55), ("heart", (0.1, 0.05, 0.0), 1.0))
BALLS += (("lungs", (1.0, -0.1, 0.1), 0.9), ("spleen", (-1.8, 0.0, 0.2), 0.3))
GRID = ["--dims", *map(str, DIMS), "--bounds", *map(str, BOUNDS), "--mode", "solid"]
GRID += ["--backend", "exact", "--quiet"]


def ball(center, radius):
    source = vtk.vtkSphereSource()
    source.SetCenter(*center)
    source.SetRadius(radius)
    source.SetThetaResolution(40)
    source.SetPhiResolution(24)
    source.Update()
    return source.GetOutput()


def exact_solid(mesh):
    """The exact reference's solid of `mesh` alone on the test grid (0/1)."""
    vox = slicemap.vtkSlicemapExactVoxelizer()
    vox.SetInputData(mesh)
    vox.SetDimensions(*DIMS)
    vox.SetModelBounds(*BOUNDS)
    vox.SetModeToSolid()
    vox.Update()
    return volume_array(vox.GetOutput()).copy()


def apply_policy(solids, policy, ids=None):
    """The label volume of `solids` (one 0/1 array a part, label ids `ids`,
    by default 1, 2, ...) under `policy`: the parts painted from the lowest
    rank to the highest, so that the winner is painted last."""
    ids = ids or list(range(1, len(solids) + 1))
    order = list(range(len(solids)))  # last: the later part wins
    if policy == "first":
        order.reverse()
    elif policy == "smallest":
        order.sort(key=lambda i: (-int(solids[i].sum()), i))
    elif policy.startswith("priority="):
        listed = [int(label) for label in policy.split("=")[1].split(",")]
        ranked = [ids.index(label) for label in reversed(listed)]
        order = [i for i in order if i not in ranked] + ranked
    labels = numpy.zeros(DIMS, dtype=numpy.uint8)
    for i in order:
        labels[solids[i] != 0] = ids[i]
    return labels


def stats_of(out):
    return json.loads(out.strip().splitlines()[-1])


class TestLabelCommandLine(TemporaryDirectoryTestCase):
    def setUp(self):
        super().setUp()
        self.meshes = {name: ball(center, radius) for name, center, radius in BALLS}
        self.files = []
        for name, mesh in self.meshes.items():
            self.files.append(self.path(name + ".stl"))
            write_mesh(self.files[-1], mesh)
        self.solids = [exact_solid(self.meshes[name]) for name, _, _ in BALLS]

    def voxelize(self, *args):
        code, out, err = run_slicemap("voxelize", *args, *GRID, "--stats")
        self.assertEqual(code, 0, err)
        return stats_of(out)

    def check_table(self, stats, labels, names):
        voxel = numpy.prod([(BOUNDS[2 * a + 1] - BOUNDS[2 * a]) / DIMS[a] for a in range(3)])
        table = [
            {"id": i, "name": name, "voxels": int((labels == i).sum())}
            for i, name in enumerate(names, 1)
        ]
        self.assertEqual(
            [{k: e[k] for k in ("id", "name", "voxels")} for e in stats["labels"]], table
        )
        for entry in stats["labels"]:
            self.assertAlmostEqual(entry["volume"], entry["voxels"] * voxel, delta=1e-9)
        contested = int((sum(solid != 0 for solid in self.solids) > 1).sum())
        self.assertEqual(stats["contested_voxels"], contested)

    def test_several_files_each_policy(self):
        names = [name for name, _, _ in BALLS]
        volumes = set()
        for policy in ("last", "first", "smallest", "priority=2,4,1"):
            with self.subTest(policy=policy):
                out = self.path(f"anatomy-{policy.split('=')[0]}.nii.gz")
                stats = self.voxelize(*self.files, "--labels", "--overlap", policy, "-o", out)
                expected = apply_policy(self.solids, policy)
                volumes.add(expected.tobytes())
                back = read_volume(out)
                got = volume_array(back, "Labels")
                self.assertEqual(int((got != expected).sum()), 0, policy)
                self.check_table(stats, expected, names)
                self.assertEqual(label_table(back)["labels"], stats["labels"])
                self.assertEqual(stats["input"], self.files)
                with open(out[: -len(".nii.gz")] + ".json") as stream:
                    self.assertEqual(json.load(stream)["labels"], stats["labels"])
        self.assertGreater(stats["contested_voxels"], 100)  # the parts do overlap
        self.assertEqual(len(volumes), 4)  # and each policy gives another volume

    def test_default_policy_is_last_and_vdb_holds_labels(self):
        out = self.path("anatomy.vdb")
        stats = self.voxelize(*self.files, "--labels", "-o", out)
        expected = apply_policy(self.solids, "last")
        back = read_volume(out)
        self.assertEqual(int((volume_array(back, "Labels") != expected).sum()), 0)
        self.assertEqual(label_table(back)["labels"], stats["labels"])
        self.assertEqual(
            sorted(os.listdir(self.dir)),
            sorted([*map(os.path.basename, self.files), "anatomy.vdb"]),
        )

    def test_picture_colours_each_label(self):
        """--picture draws each label's boundary in its colour (slicemap.picture's
        LABEL_COLORS by id): every part shows in its own hue, which the picture
        of the union alone (Labels removed) has nowhere."""
        from vtkmodules.vtkIOImage import vtkPNGReader
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader

        from slicemap.picture import LABEL_COLORS, render_volume

        out, picture = self.path("parts.vti"), self.path("parts.png")
        code, _, err = run_slicemap(
            "voxelize", *self.files, "--labels", "-o", out, *GRID, "--picture", picture
        )
        self.assertEqual(code, 0, err)
        self.assertNotIn("ERR|", err)
        reader = vtkXMLImageDataReader()
        reader.SetFileName(out)
        reader.Update()
        union = vtk.vtkImageData()
        union.ShallowCopy(reader.GetOutput())
        union.GetPointData().RemoveArray("Labels")
        render_volume(union, self.path("union.png"))

        def hsv(path):  # each pixel's hue (degrees) and saturation
            png = vtkPNGReader()
            png.SetFileName(path)
            png.Update()
            rgb = volume_array(png.GetOutput()).reshape(-1, 3).astype(float) / 255.0
            high, low = rgb.max(axis=1), rgb.min(axis=1)
            span = numpy.maximum(high - low, 1e-9)
            r, g, b = rgb.T
            sector = numpy.select([high == r, high == g], [(g - b) / span % 6, (b - r) / span + 2])
            hue = numpy.where((high == r) | (high == g), sector, (r - g) / span + 4) * 60.0
            return hue, numpy.where(high > 0, (high - low) / numpy.maximum(high, 1e-9), 0.0)

        # shading pales the colours and turns hues by up to 30 degrees (channels
        # clip in the highlights); the background (blue-grey) stays below 0.36
        pictures = {"labels": hsv(picture), "union": hsv(self.path("union.png"))}
        for label, (name, _, _) in enumerate(BALLS, start=1):
            color = LABEL_COLORS[label % len(LABEL_COLORS)]
            wanted = colorsys.rgb_to_hsv(*color)[0] * 360.0
            counts = {
                key: int(
                    ((abs((hue - wanted + 180.0) % 360.0 - 180.0) < 35.0) & (sat > 0.38)).sum()
                )
                for key, (hue, sat) in pictures.items()
            }
            with self.subTest(part=name, counts=counts):
                self.assertGreater(counts["labels"], 300, "the part shows in its colour")
                if label != 4:  # (orange: the union's own hue)
                    self.assertLess(counts["union"], 30, "a colour the union's picture lacks")

    def test_nodes_of_one_glb(self):
        """Each node of a glTF file is a label (its translation applied), named by
        the reader's node and mesh names."""
        from slicemap_test_helpers import write_gltf

        names = ("heart", "lungs")
        shift = (0.3, 0.0, 0.0)
        meshes = [self.meshes[name] for name in names]
        write_gltf(self.path("parts.glb"), meshes, translations=[(0, 0, 0), shift])
        stats = self.voxelize(self.path("parts.glb"), "--labels", "-o", self.path("parts.vti"))
        moved = vtk.vtkTransformPolyDataFilter()
        transform = vtk.vtkTransform()
        transform.Translate(*shift)
        moved.SetTransform(transform)
        moved.SetInputData(self.meshes["lungs"])
        moved.Update()
        solids = [exact_solid(self.meshes["heart"]), exact_solid(moved.GetOutput())]
        got = volume_array(read_volume(self.path("parts.vti")), "Labels")
        # float32 positions: a voxel centre within rounding of a face may go either way
        self.assertLess(int((got != apply_policy(solids, "last")).sum()), 5)
        self.assertEqual([e["name"] for e in stats["labels"]], ["Node_0/Mesh_0", "Node_1/Mesh_1"])

    def test_blocks_of_one_vtm(self):
        blocks = vtk.vtkMultiBlockDataSet()
        for index, (name, _, _) in enumerate(BALLS):
            blocks.SetBlock(index, self.meshes[name])
            blocks.GetMetaData(index).Set(vtk.vtkCompositeDataSet.NAME(), name.upper())
        writer = vtk.vtkXMLMultiBlockDataWriter()
        writer.SetFileName(self.path("parts.vtm"))
        writer.SetInputData(blocks)
        writer.Write()
        stats = self.voxelize(self.path("parts.vtm"), "--labels", "-o", self.path("parts.npy"))
        expected = apply_policy(self.solids, "last")
        got = volume_array(read_volume(self.path("parts.npy")), "Labels")
        self.assertEqual(int((got != expected).sum()), 0)
        self.check_table(stats, expected, [name.upper() for name, _, _ in BALLS])
        # one file that is not composite: one label, named by the file
        stats = self.voxelize(self.files[1], "--labels", "-o", self.path("one.npy"))
        got = volume_array(read_volume(self.path("one.npy")), "Labels")
        self.assertEqual(int((got != self.solids[1]).sum()), 0)
        self.assertEqual([(e["id"], e["name"]) for e in stats["labels"]], [(1, BALLS[1][0])])
        self.assertEqual(stats["contested_voxels"], 0)

    def test_label_array_and_components(self):
        parts = vtk.vtkAppendPolyData()
        materials = (4, 9, 0, 9)  # 0: not voxelized
        for (name, _, _), material in zip(BALLS, materials):
            mesh = vtk.vtkPolyData()
            mesh.DeepCopy(self.meshes[name])
            ids = vtk.vtkIntArray()
            ids.SetName("MaterialId")
            for _ in range(mesh.GetNumberOfCells()):
                ids.InsertNextValue(material)
            mesh.GetCellData().AddArray(ids)
            parts.AddInputData(mesh)
        parts.Update()
        write_mesh(self.path("assembly.vtp"), parts.GetOutput())
        stats = self.voxelize(
            self.path("assembly.vtp"), "--label-array", "MaterialId", "-o", self.path("m.vti")
        )
        by_material = [self.solids[0], numpy.maximum(self.solids[1], self.solids[3])]
        expected = apply_policy(by_material, "last", ids=[4, 9])
        got = volume_array(read_volume(self.path("m.vti")), "Labels")
        self.assertEqual(int((got != expected).sum()), 0)
        self.assertEqual([entry["id"] for entry in stats["labels"]], [4, 9])
        # four components (the balls share no point), labelled in the order of their cells
        stats = self.voxelize(
            self.path("assembly.vtp"), "--label-by", "component", "-o", self.path("c.mha")
        )
        expected = apply_policy(self.solids, "last")
        got = volume_array(read_volume(self.path("c.mha")), "Labels")
        self.assertEqual(int((got != expected).sum()), 0)
        self.assertEqual(len(stats["labels"]), 4)

    def test_usage_errors_before_reading(self):
        missing = [self.path("missing-a.stl"), self.path("missing-b.stl")]
        out = ["-o", self.path("out.nii.gz")]
        for args, message in (
            ([*missing, *out], "or --labels"),
            ([*missing, "--labels", "--label-by", "component", *out], "choose one source"),
            ([missing[0], "--overlap", "first", *out], "--overlap decides between labels"),
            (
                [missing[0], "--labels", "--overlap", "bogus", *out],
                "must be one of 'Last', 'First'",
            ),
            ([missing[0], "--labels", "--overlap", "priority=", *out], "lists labels"),
            (
                [missing[0], "--labels", "--overlap", "priority=1,x", *out],
                "takes labels (integers)",
            ),
            ([missing[0], "--labels", "--overlap", "priority=2,2", *out], "each listed once"),
            ([missing[0], "--labels", "--overlap", "priority=0", *out], "each listed once"),
            ([missing[0], "--label-by", "block", *out], "invalid choice"),
            ([missing[0], "--label-array", "", *out], "needs the name"),
            (["--labels", *out], "--label-by component"),
            ([missing[0], missing[0], "--labels", *out], "given twice"),
            (
                [missing[0], "--labels", "--grid", "adaptive", "-o", self.path("a.vts")],
                "uniform grid",
            ),
        ):
            with self.subTest(args=args[-5:]):
                code, _, err = run_slicemap("voxelize", *args)
                self.assertEqual(code, 2, err)
                self.assertIn(message, err)
                self.assertNotIn("no such file", err)
        self.assertEqual(sorted(os.listdir(self.dir)), sorted(map(os.path.basename, self.files)))

    def test_failures_write_nothing(self):
        before = sorted(os.listdir(self.dir))
        with open(self.path("scan.json"), "w") as stream:
            stream.write("the user's notes\n")
        code, _, err = run_slicemap(
            "voxelize", self.path("missing.stl"), "--labels", "-o", self.path("scan.nii"), *GRID
        )
        self.assertEqual(code, 1, err)
        self.assertIn("scan.json, which exists", err)  # found before reading the input
        with open(self.path("scan.json")) as stream:
            self.assertEqual(stream.read(), "the user's notes\n")
        for args, message in (
            ([self.files[0], "--label-array", "Missing"], "'Missing' is not a cell array"),
            ([*self.files, "--labels", "--overlap", "priority=9,1"], "label 9"),
        ):
            with self.subTest(args=args[-3:]):
                code, _, err = run_slicemap("voxelize", *args, "-o", self.path("bad.nii.gz"), *GRID)
                self.assertEqual(code, 1, err)
                self.assertIn(message, err)
        self.assertEqual(sorted(os.listdir(self.dir)), sorted(before + ["scan.json"]))


if __name__ == "__main__":
    unittest.main()
