# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Label volumes (vtkSlicemapVoxelizerBase's LabelSource and OverlapPolicy).

Every label is checked against the exact backend's run of that part alone on
the same grid, combined here in numpy by the policy (independent of the C++
painting): by block, by cell array, by component; each overlap policy and
its contested voxels on overlapping spheres of fixed seeds; a part's inward
cavity empty of that part only; surface, conservative and FuseAxes; pieces
equal to the whole; the GPU backend equal to its own per-part runs and to the
exact one off ties; a composite input without labels equal to its appended
leaves; bad input refused with messages that say why.
"""

import os
import unittest

import numpy as np
import vtk  # noqa: F401  (the package must coexist with the full vtk import)
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkIntArray
from vtkmodules.vtkCommonDataModel import (
    vtkCompositeDataSet,
    vtkImageData,
    vtkMultiBlockDataSet,
    vtkPartitionedDataSet,
    vtkPartitionedDataSetCollection,
    vtkPolyData,
)
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkReverseSense
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkSphereSource

import slicemap
from slicemap.pipeline import update

DATA = os.environ.get("SLICEMAP_TEST_DATA", "")
Base = slicemap.vtkSlicemapVoxelizerBase
DIMS = (28, 24, 26)
BOUNDS = (-2.0, 2.0, -1.8, 1.8, -1.9, 1.9)
POLICIES = {
    "last": Base.OVERLAP_LAST,
    "first": Base.OVERLAP_FIRST,
    "smallest": Base.OVERLAP_SMALLEST,
    "priority": Base.OVERLAP_PRIORITY,
}


def sphere(center, radius, flip=False, resolution=20):
    source = vtkSphereSource()
    source.SetCenter(*center)
    source.SetRadius(radius)
    source.SetThetaResolution(resolution)
    source.SetPhiResolution(resolution)
    source.Update()
    if not flip:
        return source.GetOutput()
    reverse = vtkReverseSense()
    reverse.SetInputConnection(source.GetOutputPort())
    reverse.Update()
    return reverse.GetOutput()


def cube(center, length):
    source = vtkCubeSource()
    source.SetCenter(*center)
    source.SetXLength(length)
    source.SetYLength(length * 0.8)
    source.SetZLength(length * 1.2)
    source.Update()
    return source.GetOutput()


def appended(parts):
    append = vtkAppendPolyData()
    for part in parts:
        append.AddInputData(part)
    append.Update()
    return append.GetOutput()


def multiblock(parts, names=()):
    blocks = vtkMultiBlockDataSet()
    for i, part in enumerate(parts):
        blocks.SetBlock(i, part)
        if i < len(names):
            blocks.GetMetaData(i).Set(vtkCompositeDataSet.NAME(), names[i])
    return blocks


def random_parts(seed, count=4):
    """Overlapping spheres and a box of fixed seeds, inside BOUNDS."""
    rng = np.random.default_rng(seed)
    parts = [
        sphere(
            rng.uniform(-0.7, 0.7, 3), rng.uniform(0.45, 0.95), resolution=int(rng.integers(12, 24))
        )
        for _ in range(count - 1)
    ]
    parts.insert(
        int(rng.integers(0, count)), cube(rng.uniform(-0.5, 0.5, 3), rng.uniform(0.6, 1.2))
    )
    return parts


def voxelizer(data, backend="exact", mode=None, fuse=False, dims=DIMS, bounds=BOUNDS, **labels):
    kind = slicemap.vtkSlicemapVoxelizer if backend == "gpu" else slicemap.vtkSlicemapExactVoxelizer
    v = kind()
    v.SetInputData(data)
    v.SetDimensions(*dims)
    v.SetModelBounds(*bounds)
    if mode is not None:
        v.SetMode(mode)
    v.SetFuseAxes(fuse)
    if "source" in labels:
        v.SetLabelSource(labels["source"])
    if "array" in labels:
        v.SetLabelArrayName(labels["array"])
    if "policy" in labels:
        v.SetOverlapPolicy(labels["policy"])
    for label in labels.get("priority", ()):
        v.AddLabelPriority(label)
    return v


def scalars(image, name):
    return vtk_to_numpy(image.GetPointData().GetArray(name)).copy()


def own_solids(parts, **options):
    """Each part alone on the grid (Occupancy, bool)."""
    return [scalars(update(voxelizer(part, **options)), "Occupancy") > 0 for part in parts]


def reference(solids, ids, policy, priority=()):
    """The policy applied to the parts' own solids, in numpy."""
    order = list(range(len(solids)))
    if policy == "first":
        order.reverse()
    elif policy == "smallest":
        order.sort(key=lambda i: -int(solids[i].sum()))  # stable: equal counts as last
    elif policy == "priority":
        rank = {label: place for place, label in enumerate(priority)}
        order.sort(key=lambda i: -rank.get(ids[i], len(priority)))
    labels = np.zeros(solids[0].shape, np.int64)
    for i in order:
        labels[solids[i]] = ids[i]
    contested = int((np.sum(solids, axis=0) > 1).sum())
    return labels, contested


class TestLabels(unittest.TestCase):
    def check(self, image, v, expected, contested):
        labels = scalars(image, "Labels")
        np.testing.assert_array_equal(labels, expected)
        self.assertEqual(v.GetNumberOfContestedVoxels(), contested)
        self.assertEqual(image.GetPointData().GetScalars().GetName(), "Labels")
        np.testing.assert_array_equal(scalars(image, "Occupancy"), expected > 0)
        fields = image.GetFieldData()
        ids = vtk_to_numpy(fields.GetArray("LabelIds"))
        counts = vtk_to_numpy(fields.GetArray("LabelVoxelCounts"))
        np.testing.assert_array_equal(counts, [(expected == i).sum() for i in ids])
        spacing = image.GetSpacing()
        np.testing.assert_allclose(
            vtk_to_numpy(fields.GetArray("LabelVolumes")), counts * np.prod(spacing)
        )
        self.assertEqual(vtk_to_numpy(fields.GetArray("ContestedVoxels"))[0], contested)
        return labels

    def test_policies_on_random_scenes(self):
        for seed in (25, 26, 27):
            parts = random_parts(seed)
            solids = own_solids(parts)
            ids = list(range(1, len(parts) + 1))
            for name, policy in POLICIES.items():
                priority = (3, 1) if name == "priority" else ()
                with self.subTest(seed=seed, policy=name):
                    v = voxelizer(
                        multiblock(parts),
                        source=Base.LABELS_BLOCKS,
                        policy=policy,
                        priority=priority,
                    )
                    image = update(v)
                    expected, contested = reference(solids, ids, name, priority)
                    self.assertGreater(contested, 0)  # the scene overlaps
                    self.check(image, v, expected, contested)
                    self.assertEqual(v.GetNumberOfLabels(), len(parts))

    def test_small_parts_side_by_side_and_large_in_turn(self):
        # parts of at most a thread's share of the triangles (or 50,000) run side by side
        # on workers (vtkSlicemapLabelSolids.cxx), larger ones on the filter itself: both equal the
        # parts' own solids, and a worker's warning (a part facing inward) reaches the
        # filter's observers as the filter's
        large = sphere((0.4, 0.1, 0.0), 1.1, resolution=170)
        self.assertGreater(large.GetNumberOfPolys(), 50000)
        small = [sphere((-0.9 + 0.45 * i, -0.6, 0.3), 0.5, flip=i == 2) for i in range(5)]
        parts = small[:2] + [large] + small[2:]
        solids = own_solids(parts)
        v = voxelizer(multiblock(parts + [vtkPolyData()]), source=Base.LABELS_BLOCKS)
        warnings = []

        def keep(caller, event, text):
            warnings.append(text)

        keep.CallDataType = vtk.VTK_STRING
        v.AddObserver(vtk.vtkCommand.WarningEvent, keep)
        image = update(v)
        expected, contested = reference(solids + [np.zeros_like(solids[0])], range(1, 8), "last")
        self.check(image, v, expected, contested)
        # the statistics: the parts' own added up (-1 where no part computed one), the
        # empty block adding nothing
        alone = [voxelizer(part) for part in parts]
        for part in alone:
            update(part)
        for name in ("Components", "ReversedComponents", "OpenEdges", "BoundaryLoops"):
            values = [getattr(part, f"GetNumberOf{name}")() for part in alone]
            known = [value for value in values if value >= 0]
            with self.subTest(statistic=name):
                self.assertEqual(getattr(v, f"GetNumberOf{name}")(), sum(known) if known else -1)
        self.assertEqual(v.GetNumberOfComponents(), 6)
        self.assertEqual(v.GetNumberOfReversedComponents(), 1)
        address = f"0x{int(v.__this__.split('_')[1], 16):x}"
        self.assertEqual(len(warnings), 1, warnings)
        self.assertIn(f"vtkSlicemapExactVoxelizer ({address}): 1 closed components", warnings[0])

    def test_labels_array_refilled_only_when_unshared(self):
        # as Occupancy (TestSlicemapOutputReuse): the previous update's Labels array is
        # refilled in place when no one else holds it; one a caller holds keeps its values
        parts = random_parts(25)
        v = voxelizer(multiblock(parts), source=Base.LABELS_BLOCKS)

        def labels_of(policy):
            v.SetOverlapPolicy(POLICIES[policy])
            image = update(v)
            fresh = voxelizer(multiblock(parts), source=Base.LABELS_BLOCKS, policy=POLICIES[policy])
            np.testing.assert_array_equal(
                scalars(image, "Labels"), scalars(update(fresh), "Labels")
            )
            return image.GetPointData().GetArray("Labels")

        first = labels_of("last").__this__
        self.assertEqual(labels_of("first").__this__, first)
        held = labels_of("smallest")
        kept = vtk_to_numpy(held).copy()
        self.assertNotEqual(labels_of("last").__this__, held.__this__)
        np.testing.assert_array_equal(vtk_to_numpy(held), kept)

    def test_block_names_and_partitioned_collection(self):
        parts = [sphere((-0.8, 0, 0), 0.7), sphere((0.8, 0, 0), 0.7)]
        v = voxelizer(multiblock(parts, ["heart"]), source=Base.LABELS_BLOCKS)
        image = update(v)
        names = image.GetFieldData().GetAbstractArray("LabelNames")
        self.assertEqual([names.GetValue(i) for i in range(2)], ["heart", "block 2"])
        collection = vtkPartitionedDataSetCollection()
        for i, part in enumerate(parts):
            partitioned = vtkPartitionedDataSet()
            partitioned.SetPartition(0, part)
            collection.SetPartitionedDataSet(i, partitioned)
        other = update(voxelizer(collection, source=Base.LABELS_BLOCKS))
        np.testing.assert_array_equal(scalars(other, "Labels"), scalars(image, "Labels"))
        self.assertEqual(sorted(np.unique(scalars(image, "Labels"))), [0, 1, 2])

    def test_composite_without_labels_is_the_appended_surface(self):
        parts = random_parts(31)
        whole = scalars(update(voxelizer(appended(parts))), "Occupancy")
        for data in (multiblock(parts), multiblock([multiblock(parts[:2]), *parts[2:]])):
            image = update(voxelizer(data))
            np.testing.assert_array_equal(scalars(image, "Occupancy"), whole)
            self.assertIsNone(image.GetPointData().GetArray("Labels"))

    def test_cell_array(self):
        parts = [sphere((-0.9, 0, 0), 0.8), sphere((0.3, 0, 0), 0.8), cube((1.2, 0, 0), 0.8)]
        values = (7, 300, 0)  # 0: background, not voxelized
        for part, value in zip(parts, values):
            array = vtkIntArray()
            array.SetName("MaterialId")
            array.SetNumberOfValues(part.GetNumberOfCells())
            array.Fill(value)
            part.GetCellData().AddArray(array)
        mesh = appended(parts)
        v = voxelizer(mesh, source=Base.LABELS_CELL_ARRAY, array="MaterialId")
        image = update(v)
        solids = own_solids(parts[:2])
        expected, contested = reference(solids, [7, 300], "last")
        labels = self.check(image, v, expected, contested)
        self.assertEqual(labels.dtype, np.uint16)  # 300 > 255
        self.assertEqual(list(vtk_to_numpy(image.GetFieldData().GetArray("LabelIds"))), [7, 300])
        names = image.GetFieldData().GetAbstractArray("LabelNames")
        self.assertEqual(names.GetValue(1), "MaterialId 300")

    def test_cell_array_through_triangulation(self):
        # quads and a vertex before them: labels follow their cells through vtkTriangleFilter
        from vtkmodules.vtkCommonCore import vtkPoints
        from vtkmodules.vtkCommonDataModel import vtkCellArray

        vertex = vtkPolyData()
        vertex_points = vtkPoints()
        vertex_points.InsertNextPoint(0.0, 0.0, 0.0)
        vertex.SetPoints(vertex_points)
        cells = vtkCellArray()
        cells.InsertNextCell(1, [0])
        vertex.SetVerts(cells)
        parts = [vertex, cube((-0.6, 0, 0), 1.0), sphere((0.6, 0, 0), 0.7)]
        for part, value in zip(parts, (77, 5, 9)):
            array = vtkIntArray()
            array.SetName("MaterialId")
            array.SetNumberOfValues(part.GetNumberOfCells())
            array.Fill(value)
            part.GetCellData().AddArray(array)
        v = voxelizer(appended(parts), source=Base.LABELS_CELL_ARRAY, array="MaterialId")
        image = update(v)
        expected, contested = reference(own_solids(parts[1:]), [5, 9], "last")
        self.check(image, v, expected, contested)
        ids = vtk_to_numpy(image.GetFieldData().GetArray("LabelIds"))
        self.assertEqual(list(ids), [5, 9, 77])  # 77: the vertex's, no voxels

    def test_label_types(self):
        part = sphere((0, 0, 0), 1.0)
        for value, dtype in ((255, np.uint8), (256, np.uint16), (70000, np.uint32)):
            array = vtkIntArray()
            array.SetName("id")
            array.SetNumberOfValues(part.GetNumberOfCells())
            array.Fill(value)
            part.GetCellData().AddArray(array)
            v = voxelizer(part, source=Base.LABELS_CELL_ARRAY, array="id")
            v.UpdateInformation()  # what downstream filters are told before the data
            announced = vtkImageData.GetScalarType(v.GetOutputInformation(0))
            labels = scalars(update(v), "Labels")
            self.assertEqual(labels.dtype, dtype)
            self.assertEqual(sorted(np.unique(labels)), [0, value])
            self.assertEqual(
                announced, v.GetOutput().GetPointData().GetArray("Labels").GetDataType()
            )

    def test_components_are_the_blocks(self):
        parts = [sphere((-1.0, 0, 0), 0.6), cube((0.2, 0.1, 0), 0.9), sphere((1.1, 0, 0), 0.5)]
        by_blocks = update(voxelizer(multiblock(parts), source=Base.LABELS_BLOCKS))
        v = voxelizer(appended(parts), source=Base.LABELS_COMPONENTS)
        by_components = update(v)
        np.testing.assert_array_equal(
            scalars(by_components, "Labels"), scalars(by_blocks, "Labels")
        )
        self.assertEqual(v.GetNumberOfLabels(), 3)  # the cube welded by coordinates: one part

    def test_cavity_is_empty_of_its_part_only(self):
        shell = appended([sphere((0, 0, 0), 1.5), sphere((0, 0, 0), 0.9, flip=True)])
        core = sphere((0, 0, 0), 0.5)
        v = voxelizer(
            multiblock([shell, core]), source=Base.LABELS_BLOCKS, policy=Base.OVERLAP_FIRST
        )
        image = update(v)
        expected, contested = reference(own_solids([shell, core]), [1, 2], "first")
        labels = self.check(image, v, expected, contested).reshape(DIMS[::-1])
        self.assertEqual(contested, 0)
        centre = [(d - 1) // 2 for d in DIMS[::-1]]
        self.assertEqual(labels[tuple(centre)], 2)
        self.assertGreater((labels == 1).sum(), 0)

    def test_modes_and_fuse_axes(self):
        parts = random_parts(40)
        ids = list(range(1, len(parts) + 1))
        for mode, fuse in ((Base.SURFACE, False), (Base.CONSERVATIVE, False), (Base.SOLID, True)):
            with self.subTest(mode=mode, fuse=fuse):
                solids = own_solids(parts, mode=mode, fuse=fuse)
                v = voxelizer(multiblock(parts), mode=mode, fuse=fuse, source=Base.LABELS_BLOCKS)
                progress = []

                def record(caller, _, progress=progress):
                    progress.append(caller.GetProgress())

                v.AddObserver("ProgressEvent", record)
                expected, contested = reference(solids, ids, "last")
                self.check(update(v), v, expected, contested)
                # each label's runs (three axes fused) within its share: never back
                self.assertEqual(progress, sorted(progress))
                self.assertEqual(progress[-1], 1.0)

    def test_auto_mode_per_label(self):
        # a closed part fills, an open one takes the winding rule, a sheet stays a shell
        from vtkmodules.vtkFiltersSources import vtkPlaneSource

        closed = sphere((-0.9, 0, 0), 0.7)
        holed = vtkPolyData()
        holed.DeepCopy(sphere((0.6, 0, 0), 0.8))
        for cell in range(holed.GetNumberOfCells()):
            if holed.GetCell(cell).GetBounds()[5] > 0.7:
                holed.DeleteCell(cell)
        holed.RemoveDeletedCells()
        plane = vtkPlaneSource()
        plane.SetOrigin(-1.5, -1.5, 1.2)
        plane.SetPoint1(1.5, -1.5, 1.2)
        plane.SetPoint2(-1.5, 1.5, 1.2)
        plane.Update()
        parts = [closed, holed, plane.GetOutput()]
        v = voxelizer(multiblock(parts), source=Base.LABELS_BLOCKS)
        image = update(v)
        expected, contested = reference(own_solids(parts), [1, 2, 3], "last")
        self.check(image, v, expected, contested)
        self.assertEqual(v.GetResolvedModeAsString(), "Solid")
        self.assertEqual(v.GetResolvedFillRuleAsString(), "Winding")
        solid = own_solids([closed], mode=Base.SOLID)[0]
        np.testing.assert_array_equal(expected == 1, solid)  # filled, not a shell
        self.assertGreater(v.GetNumberOfBoundaryLoops(), 0)

    def test_pieces_equal_the_whole(self):
        parts = random_parts(41)
        for policy, fuse in ((Base.OVERLAP_LAST, False), (Base.OVERLAP_SMALLEST, True)):
            v = voxelizer(multiblock(parts), fuse=fuse, source=Base.LABELS_BLOCKS, policy=policy)
            whole = scalars(update(v), "Labels").reshape(DIMS[::-1])
            for piece in range(3):
                v.UpdatePiece(piece, 3, 0)
                image = v.GetOutput()
                x0, x1, y0, y1, z0, z1 = image.GetExtent()
                np.testing.assert_array_equal(
                    scalars(image, "Labels").reshape(z1 - z0 + 1, y1 - y0 + 1, x1 - x0 + 1),
                    whole[z0 : z1 + 1, y0 : y1 + 1, x0 : x1 + 1],
                )

    def test_gpu_equals_its_parts_and_exact_off_ties(self):
        scenes = [random_parts(50), random_parts(51)]
        bunny = slicemap.vtkSlicemapOFFReader()
        bunny.SetFileName(os.path.join(DATA, "meshes", "bunny00.off"))
        mesh = update(bunny)
        center = np.array(mesh.GetCenter())
        scale = 1.6 / max(mesh.GetLength(), 1e-12)
        points = (vtk_to_numpy(mesh.GetPoints().GetData()) - center) * scale
        near, far = vtkPolyData(), vtkPolyData()
        for copy, shift in ((near, -0.35), (far, 0.35)):
            copy.DeepCopy(mesh)
            copy.GetPoints().SetData(numpy_to_vtk(points + [shift, 0, 0], deep=True))
        scenes.append([near, far])
        for i, parts in enumerate(scenes):
            ids = list(range(1, len(parts) + 1))
            gpu = update(voxelizer(multiblock(parts), backend="gpu", source=Base.LABELS_BLOCKS))
            exact = update(voxelizer(multiblock(parts), source=Base.LABELS_BLOCKS))
            expected, _ = reference(own_solids(parts, backend="gpu"), ids, "last")
            with self.subTest(scene=i):
                np.testing.assert_array_equal(scalars(gpu, "Labels"), expected)
                differ = (scalars(gpu, "Labels") != scalars(exact, "Labels")).sum()
                self.assertLessEqual(differ, 0.001 * expected.size)  # ties only
        parts = scenes[0]
        for mode in (Base.SURFACE, Base.CONSERVATIVE):
            with self.subTest(mode=mode):
                gpu = voxelizer(multiblock(parts), "gpu", mode, source=Base.LABELS_BLOCKS)
                expected, contested = reference(
                    own_solids(parts, backend="gpu", mode=mode), [1, 2, 3, 4], "last"
                )
                self.check(update(gpu), gpu, expected, contested)

    def test_bad_input(self):
        part = sphere((0, 0, 0), 1.0)
        floats = vtkFloatArray()
        floats.SetName("density")
        floats.SetNumberOfValues(part.GetNumberOfCells())
        floats.Fill(1.0)
        part.GetCellData().AddArray(floats)
        negative = vtkIntArray()
        negative.SetName("signed")
        negative.SetNumberOfValues(part.GetNumberOfCells())
        negative.Fill(2)
        negative.SetValue(5, -1)
        part.GetCellData().AddArray(negative)
        cases = [
            ({"array": "MaterialId"}, "its cell arrays: density, signed"),
            ({"array": "density"}, "'density' is float"),
            ({"array": "signed"}, "has -1 at cell 5"),
        ]
        for options, message in cases:
            with self.subTest(message=message):
                v = voxelizer(part, source=Base.LABELS_CELL_ARRAY, **options)
                with self.assertRaisesRegex(RuntimeError, message):
                    update(v)
        v = voxelizer(multiblock([part]), source=Base.LABELS_BLOCKS, policy=Base.OVERLAP_PRIORITY)
        v.AddLabelPriority(4)
        with self.assertRaisesRegex(RuntimeError, "LabelPriority names label 4"):
            update(v)
        v = voxelizer(part, source=Base.LABELS_BLOCKS)
        v.SetGridTypeToAdaptive()
        with self.assertRaisesRegex(RuntimeError, "not GridType Adaptive"):
            update(v)

    def test_empty_block_keeps_its_label(self):
        parts = [sphere((0, 0, 0), 1.0), vtkPolyData(), None, sphere((0.5, 0, 0), 0.5)]
        blocks = multiblock(parts)
        v = voxelizer(blocks, source=Base.LABELS_BLOCKS)
        image = update(v)
        counts = vtk_to_numpy(image.GetFieldData().GetArray("LabelVoxelCounts"))
        self.assertEqual(list(counts[1:3]), [0, 0])
        self.assertGreater(counts[3], 0)
        self.assertEqual(v.GetNumberOfLabels(), 4)

    def test_inputs_without_points(self):
        # no vtkPoints at all: labels without voxels, not a crash (it was one)
        empties = multiblock([vtkPolyData(), None])
        cases = [
            (vtkPolyData(), Base.LABELS_BLOCKS, 1),
            (empties, Base.LABELS_BLOCKS, 2),
            (vtkPolyData(), Base.LABELS_COMPONENTS, 0),
            (empties, Base.LABELS_COMPONENTS, 0),
        ]
        for data, source, count in cases:
            with self.subTest(input=data.GetClassName(), source=source):
                v = voxelizer(data, source=source)
                image = update(v)
                self.assertEqual(scalars(image, "Labels").max(), 0)
                self.assertEqual(v.GetNumberOfLabels(), count)
                counts = image.GetFieldData().GetArray("LabelVoxelCounts")
                self.assertEqual(list(vtk_to_numpy(counts)), [0] * count)

    def test_vdb_from_slabs_and_dense(self):
        """A label grid written from the voxelizer's slabs (1 MiB: 32 slices) holds its
        dense Labels and table; a bool grid of a labelled voxelizer, its dense union."""
        from slicemap.formats import label_table, read_volume

        v = voxelizer(
            multiblock(random_parts(11, 5)), source=Base.LABELS_BLOCKS, dims=(130, 120, 70)
        )
        dense = update(v)
        labels, table = scalars(dense, "Labels"), label_table(dense)
        folder = os.environ.get("SLICEMAP_TEST_OUTPUT", ".")
        for grid in ("labels", "bool"):
            with self.subTest(grid=grid):
                path = os.path.join(folder, f"slabs-{grid}.vdb")
                writer = slicemap.vtkSlicemapOpenVDBWriter()
                writer.SetInputConnection(v.GetOutputPort())
                writer.SetFileName(path)
                writer.SetTileMemoryLimit(1)
                if grid == "labels":
                    writer.SetGridTypeToLabels()
                update(writer, run=writer.Write)
                back = read_volume(path)
                if grid == "labels":
                    self.assertIsNone(v.GetOutput().GetPointData().GetArray("Labels"))
                    self.assertEqual(label_table(back), table)
                    np.testing.assert_array_equal(scalars(back, "Labels"), labels)
                else:
                    np.testing.assert_array_equal(scalars(back, "Labels") != 0, labels != 0)
                self.assertGreater(table["contested_voxels"], 0)

    def test_simple_keywords(self):
        from slicemap.simple import Fetch, Voxelize

        parts = random_parts(60)
        solids = own_solids(parts)
        options = dict(Dimensions=DIMS, ModelBounds=BOUNDS, Backend="Exact")
        image = Fetch(
            Voxelize(Input=multiblock(parts), Labels="blocks", Overlap="priority=2,4", **options)
        )
        expected, _ = reference(solids, [1, 2, 3, 4], "priority", (2, 4))
        np.testing.assert_array_equal(scalars(image, "Labels"), expected)
        for kwargs, message in (
            ({"Labels": "colour"}, "Labels must be one of"),
            ({"Labels": "array"}, "needs LabelArray"),
            ({"Overlap": "first"}, "Overlap needs Labels"),
            ({"Labels": "blocks", "Overlap": "priority=a"}, "takes labels"),
        ):
            with self.subTest(kwargs=kwargs), self.assertRaisesRegex(ValueError, message):
                Voxelize(Input=multiblock(parts), **kwargs)


if __name__ == "__main__":
    unittest.main()
