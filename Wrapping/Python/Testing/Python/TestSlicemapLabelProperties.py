# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Label volumes, property tests (issue 25's Tests).

200 random scenes of fixed seeds (2 to 6 closed spheres, ellipsoids and boxes
of random size, position and turn, some nested in another, some disjoint, the
rest overlapping; some cut by the grid's faces) as blocks, with a random
overlap policy (a random priority list), mode, FuseAxes and grid of 16 to 24
voxels a side: the exact backend's Labels, label table and contested voxels
equal the policy applied in numpy (TestSlicemapLabels.reference) to the exact
runs of each part alone on the same grid, with 0 differences; 20 more scenes
the same on the GPU backend against its own per-part runs. 70,560 disjoint
boxes (8,000 on the GPU) labelled by a cell array of distinct ids up to
150,000 in every mode (solid on the GPU): unsigned int labels, each box the
one voxel centre it holds, computed here from the lattice. Attributes carried
in the same run as labels (blocks, a cell array with a background part,
components) equal those of the run without labels, and the labels those of
the run without attributes.
"""

import time
import unittest

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkSphereSource

from slicemap.pipeline import update

import TestSlicemapLabels as labels_test

Base = labels_test.Base
SCENES = 200
GPU_SCENES = 20
MODES = {"solid": Base.SOLID, "surface": Base.SURFACE, "conservative": Base.CONSERVATIVE}
HALF = 1.9  # the scenes' parts lie in [-HALF, HALF]^3
ATTRIBUTES = ("Colour", "Vector", "Scalar")
REDUCTIONS = ("Mean", "Max", "Min", "Area")


def shape(rng, kind, center, size):
    """A closed sphere, ellipsoid or box of radius about `size` turned at
    random; its outer and inner radius (a ball that holds it, one it holds)."""
    if kind == "box":
        source = vtkCubeSource()
        lengths = size * rng.uniform(0.9, 1.6, 3)
        source.SetXLength(lengths[0])
        source.SetYLength(lengths[1])
        source.SetZLength(lengths[2])
        outer, inner = 0.5 * np.linalg.norm(lengths), 0.5 * lengths.min()
        scale = (1.0, 1.0, 1.0)
    else:
        source = vtkSphereSource()
        source.SetRadius(1.0)
        resolution = int(rng.integers(8, 16))
        source.SetThetaResolution(resolution)
        source.SetPhiResolution(resolution)
        scale = size * (rng.uniform(0.6, 1.0, 3) if kind == "ellipsoid" else np.ones(3))
        # the facets lie inside the ball through the vertices
        outer, inner = scale.max(), scale.min() * np.cos(np.pi / resolution) ** 2
    transform = vtkTransform()
    transform.Translate(*center)
    transform.RotateWXYZ(rng.uniform(0, 360), *rng.normal(size=3))
    transform.Scale(*scale)
    move = vtkTransformPolyDataFilter()
    move.SetInputConnection(source.GetOutputPort())
    move.SetTransform(transform)
    move.Update()
    return move.GetOutput(), outer, inner


def random_scene(seed):
    """2 to 6 parts: nested in an earlier one, disjoint from all, or free
    (overlapping), then shuffled so that any of them may come first."""
    rng = np.random.default_rng(seed)
    parts, balls = [], []  # balls: (center, outer, inner)
    for _ in range(int(rng.integers(2, 7))):
        kind = rng.choice(["sphere", "ellipsoid", "box"])
        relation = rng.choice(["nested", "disjoint", "free"], p=[0.3, 0.2, 0.5])
        size = rng.uniform(0.35, 0.9)
        center = rng.uniform(-0.8, 0.8, 3)  # free parts near the middle: they overlap
        hosts = [ball for ball in balls if ball[2] > 0.45]  # room for a voxel or two
        if relation == "nested" and hosts:
            parent, _, parent_inner = hosts[int(rng.integers(len(hosts)))]
            size = rng.uniform(0.45, 0.7) * parent_inner
            # the inner part's outer ball (at most 1.6 * sqrt(3) / 2 of its size) fits
            room = max(parent_inner - 1.4 * size, 0.0)
            center = parent + rng.uniform(-1, 1, 3) * room / np.sqrt(3)
        elif relation == "disjoint":
            for _ in range(30):
                center = rng.uniform(-HALF + size, HALF - size, 3)
                if all(np.linalg.norm(center - c) > o + 1.4 * size for c, o, _ in balls):
                    break
        part, outer, inner = shape(rng, kind, center, size)
        parts.append(part)
        balls.append((center, outer, inner))
    order = rng.permutation(len(parts))
    parts = [parts[i] for i in order]
    policy = str(rng.choice(list(labels_test.POLICIES)))
    priority = ()
    if policy == "priority":
        listed = int(rng.integers(1, len(parts) + 1))
        priority = tuple(int(i) for i in rng.permutation(len(parts))[:listed] + 1)
    mode = str(rng.choice(list(MODES)))
    fuse = bool(rng.random() < 0.25)
    dims = tuple(int(d) for d in rng.integers(16, 25, 3))
    # one scene in four cropped by the grid: parts cut by its faces
    half = rng.uniform(1.3, 1.8) if rng.random() < 0.25 else 2.0
    bounds = tuple(float(b) for b in np.ravel([[-half, half]] * 3) + rng.uniform(-0.05, 0.05, 6))
    return parts, policy, priority, mode, fuse, dims, bounds


def lattice_boxes(counts, spacing, half, values):
    """Boxes of half size `half` centred on the voxel centres (2i+1) * spacing
    of a lattice of `counts` boxes, as one surface of 12 triangles a box with
    the cell array "PartId" (`values`, one a box with x fastest)."""
    corners = np.array([[x, y, z] for z in (-1, 1) for y in (-1, 1) for x in (-1, 1)]) * half
    # outward triangles of a box on the corners above (index = x + 2y + 4z)
    faces = [
        (0, 4, 6), (0, 6, 2), (1, 3, 7), (1, 7, 5), (0, 1, 5), (0, 5, 4),
        (2, 6, 7), (2, 7, 3), (0, 2, 3), (0, 3, 1), (4, 5, 7), (4, 7, 6),
    ]  # fmt: skip
    k, j, i = np.meshgrid(*[np.arange(n) for n in counts[::-1]], indexing="ij")
    centres = (np.stack([i, j, k], axis=-1).reshape(-1, 3) * 2 + 1.5) * spacing
    points = (centres[:, None, :] + corners[None]).reshape(-1, 3)
    triangles = (np.arange(len(centres))[:, None, None] * 8 + np.array(faces)[None]).reshape(-1, 3)
    mesh = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(points, deep=True))
    mesh.SetPoints(vtk_points)
    cells = vtkCellArray()
    offsets = np.arange(0, 3 * len(triangles) + 1, 3, dtype=np.int64)
    cells.SetData(
        numpy_to_vtk(offsets, deep=True),
        numpy_to_vtk(triangles.ravel().astype(np.int64), deep=True),
    )
    mesh.SetPolys(cells)
    ids = numpy_to_vtk(np.repeat(np.asarray(values, np.int32), 12), deep=True)
    ids.SetName("PartId")
    mesh.GetCellData().AddArray(ids)
    return mesh


def with_attributes(part, rng, label=None):
    """A copy of `part` with a random point colour and vector, a random cell
    scalar and, when given, a cell array "PartId" of `label`."""
    copy = vtkPolyData()
    copy.DeepCopy(part)
    points, cells = copy.GetNumberOfPoints(), copy.GetNumberOfCells()
    arrays = [
        (copy.GetPointData(), "Colour", rng.integers(0, 256, (points, 3), dtype=np.uint8)),
        (copy.GetPointData(), "Vector", rng.normal(0.0, 1.0, (points, 3))),
        (copy.GetCellData(), "Scalar", rng.uniform(-5.0, 5.0, cells)),
    ]
    if label is not None:
        arrays.append((copy.GetCellData(), "PartId", np.full(cells, label, np.int32)))
    for data, name, values in arrays:
        array = numpy_to_vtk(values, deep=True)
        array.SetName(name)
        data.AddArray(array)
    return copy


class TestLabelProperties(unittest.TestCase):
    check = labels_test.TestLabels.check

    def scene_run(self, seed, backend):
        parts, policy, priority, mode, fuse, dims, bounds = random_scene(seed)
        options = dict(backend=backend, mode=MODES[mode], fuse=fuse, dims=dims, bounds=bounds)
        solids = labels_test.own_solids(parts, **options)
        ids = list(range(1, len(parts) + 1))
        expected, contested = labels_test.reference(solids, ids, policy, priority)
        v = labels_test.voxelizer(
            labels_test.multiblock(parts),
            source=Base.LABELS_BLOCKS,
            policy=labels_test.POLICIES[policy],
            priority=priority,
            **options,
        )
        image = update(v)
        scene = dict(policy=policy, priority=priority, mode=mode, fuse=fuse, dims=dims)
        with self.subTest(seed=seed, **scene):
            self.check(image, v, expected, contested)
            self.assertEqual(v.GetNumberOfLabels(), len(parts))
        return contested > 0

    def test_random_scenes_exact(self):
        start = time.perf_counter()
        contested = sum(self.scene_run(seed, "exact") for seed in range(SCENES))
        print(f"{SCENES} scenes in {time.perf_counter() - start:.1f} s, {contested} contested")
        self.assertGreater(contested, SCENES // 4)  # the scenes do overlap
        self.assertLess(contested, SCENES)  # and some do not

    def test_random_scenes_gpu(self):
        for seed in range(1000, 1000 + GPU_SCENES):
            self.scene_run(seed, "gpu")

    def lattice_run(self, backend, modes, counts):
        """Boxes on a lattice, each half a voxel wide around a voxel centre (inside that
        voxel: its only voxel in every mode), labelled by distinct ids of fixed seed up to
        150,000 in random order (past the table that counts up to 65,535)."""
        spacing = 0.01
        values = np.random.default_rng(70000).permutation(150000)[: np.prod(counts)] + 1
        mesh = lattice_boxes(counts, spacing, 0.27 * spacing, values)
        dims = tuple(2 * n + 2 for n in counts)
        bounds = np.ravel([[0.0, d * spacing] for d in dims])
        expected = np.zeros(dims[::-1], np.uint32)
        expected[1:-1:2, 1:-1:2, 1:-1:2] = values.reshape(counts[::-1])
        for mode in modes:
            start = time.perf_counter()
            v = labels_test.voxelizer(
                mesh, backend, MODES[mode], dims=dims, bounds=bounds, source=Base.LABELS_CELL_ARRAY
            )
            v.SetLabelArrayName("PartId")
            image = update(v)
            print(f"{len(values)} parts, {backend} {mode}: {time.perf_counter() - start:.1f} s")
            with self.subTest(backend=backend, mode=mode):
                array = image.GetPointData().GetArray("Labels")
                self.assertEqual(array.GetClassName(), "vtkUnsignedIntArray")
                np.testing.assert_array_equal(vtk_to_numpy(array), expected.ravel())
                fields = image.GetFieldData()
                ids = vtk_to_numpy(fields.GetArray("LabelIds"))
                np.testing.assert_array_equal(ids, np.sort(values))
                counted = vtk_to_numpy(fields.GetArray("LabelVoxelCounts"))
                np.testing.assert_array_equal(counted, np.ones(len(values)))
                self.assertEqual(v.GetNumberOfContestedVoxels(), 0)
                self.assertEqual(v.GetNumberOfLabels(), len(values))

    def test_70000_parts_exact(self):
        self.lattice_run("exact", MODES, (42, 42, 40))

    def test_many_parts_gpu(self):
        # 8,000 parts: 70,560 take 30 s under Xvfb's llvmpipe (17 s offscreen), one run a part
        self.lattice_run("gpu", ["solid"], (20, 20, 20))

    def test_attributes_beside_labels(self):
        for seed in range(300, 312):
            rng = np.random.default_rng(seed)
            parts, policy, _, mode, fuse, dims, bounds = random_scene(seed)
            # PartId 0 (background) for the first part: its triangles still carry attributes
            parts = [with_attributes(part, rng, label=i) for i, part in enumerate(parts)]
            inputs = [
                (labels_test.multiblock(parts), dict(source=Base.LABELS_BLOCKS)),
                (labels_test.appended(parts), dict(source=Base.LABELS_CELL_ARRAY, array="PartId")),
                (labels_test.appended(parts), dict(source=Base.LABELS_COMPONENTS)),
            ]
            options = dict(
                backend="gpu" if seed % 3 == 0 else "exact",
                mode=MODES[mode],
                fuse=fuse,
                dims=dims,
                bounds=bounds,
            )
            for (data, labels), reduction in zip(inputs, rng.permutation(REDUCTIONS)):
                labels["policy"] = labels_test.POLICIES[policy]
                with self.subTest(seed=seed, labels=labels, reduction=reduction, **options):
                    self.check_attributes(data, options, labels, reduction)

    def check_attributes(self, data, options, labels, reduction):
        """Attributes with labels equal those without; Labels equal those without attributes."""
        images = []
        for source, names in ((labels, ATTRIBUTES), ({}, ATTRIBUTES), (labels, ())):
            v = labels_test.voxelizer(data, **options, **source)
            for name in names:
                v.AddAttributeArray(name)
            getattr(v, "SetAttributeReductionTo" + reduction)()
            v.SetAttributeFillValue(-3.0)
            images.append(update(v))
        with_labels, without, plain = images
        for name in ATTRIBUTES:
            np.testing.assert_array_equal(
                labels_test.scalars(with_labels, name), labels_test.scalars(without, name)
            )
        self.assertGreater((labels_test.scalars(with_labels, "Scalar") != -3.0).sum(), 0)
        labels = labels_test.scalars(with_labels, "Labels")
        np.testing.assert_array_equal(labels, labels_test.scalars(plain, "Labels"))
        self.assertGreater(labels.max(), 0)


if __name__ == "__main__":
    unittest.main()
