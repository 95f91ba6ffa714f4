# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""The winding fill rule (issue 24) against libigl's exact igl.winding_number
(PyPI libigl, in the venv of scripts/igl-venv.sh that the ctest fixture makes;
skipped with the reason only when PyPI could not be reached):

- open meshes: the solid is |w| > 1/2 at every voxel centre off ties (|w| within
  1e-6 of 1/2), on both backends and all three axes;
- damaged closed meshes (triangles removed, a cap cut off, a soup, T-junction
  cracks, flips, combinations), whose truth is the undamaged mesh's solid:
  winding is as wrong as libigl's inside test at most (plus 0.01% of the solid),
  equals it off ties, and the GPU equals the exact backend off ties;
- 200 random scenes (unions of damaged spheres, boxes and tori): exact against
  libigl, GPU against exact;
- bad input: a result or a clear error, never a crash or a hang.

Ties for the GPU (float depths) are also the centres within 1e-4 voxel of the
surface (igl.point_mesh_squared_distance), as CompareWithExact's depth ties."""

import os
import sys

VENV = os.environ.get("SLICEMAP_IGL_VENV", "")
PYTHON = os.path.join(VENV, "bin", "python")
if VENV and os.path.exists(PYTHON) and os.path.realpath(sys.prefix) != os.path.realpath(VENV):
    os.execv(PYTHON, [PYTHON] + sys.argv)  # run again inside the venv

import time  # noqa: E402
import unittest  # noqa: E402

import numpy as np  # noqa: E402
import slicemap_meshes as meshes  # noqa: E402
import vtk  # noqa: E402

from slicemap import pipeline  # noqa: E402
from slicemap.scenes import read_mesh  # noqa: E402

try:
    import igl
except ImportError:
    igl = None

DATA = os.environ.get("SLICEMAP_TEST_DATA", "")
BUNNY = os.path.join(DATA, "meshes", "bunny00.off")
TIE = 1e-6  # |w| within this of 1/2: a tie
NEAR = 1e-4  # centres nearer the surface than this many voxels: a GPU depth tie
BACKENDS = ("exact", "gpu")


def why_skipped():
    try:
        with open(VENV + ".unavailable") as reason:
            return reason.read().strip()
    except OSError:
        return f"libigl does not import (venv {VENV or 'SLICEMAP_IGL_VENV unset'})"


def closed(source):
    """(V, F) of a VTK source's closed surface, its points welded."""
    clean = vtk.vtkCleanPolyData()
    clean.SetInputConnection(source.GetOutputPort())
    clean.Update()
    return meshes.arrays(clean.GetOutput())


def sphere(theta=24, phi=16):
    source = vtk.vtkSphereSource()
    source.SetThetaResolution(theta)
    source.SetPhiResolution(phi)
    return closed(source)


def torus(u=24, v=12):
    """A closed, consistently oriented torus (ring 0.35, tube 0.15) of u x v
    quads, two triangles each (vtkParametricFunctionSource's seam, even
    cleaned, leaves edges used twice the same way)."""
    i, j = np.meshgrid(np.arange(u), np.arange(v), indexing="ij")
    a, b = 2 * np.pi * i.ravel() / u, 2 * np.pi * j.ravel() / v
    ring = 0.35 + 0.15 * np.cos(b)
    V = np.stack([ring * np.cos(a), ring * np.sin(a), 0.15 * np.sin(b)], axis=1)
    q00 = (i * v + j).ravel()
    q10 = (((i + 1) % u) * v + j).ravel()
    q01 = (i * v + (j + 1) % v).ravel()
    q11 = (((i + 1) % u) * v + (j + 1) % v).ravel()
    F = np.concatenate([np.stack([q00, q10, q11], 1), np.stack([q00, q11, q01], 1)])
    return V, F.astype(np.int64)


def box():
    return closed(vtk.vtkCubeSource())


def bunny():
    """bunny00 decimated to about 1,500 triangles (libigl's exact winding
    number costs triangles x centres), still closed."""
    decimate = vtk.vtkQuadricDecimation()
    decimate.SetInputData(read_mesh(BUNNY))
    decimate.SetTargetReduction(0.98)
    decimate.Update()
    return meshes.arrays(decimate.GetOutput())


def moved(V, rng, scale=(0.4, 0.9)):
    """V rotated, scaled and moved at random inside the unit cube."""
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    angle = rng.uniform(0, np.pi)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    rotation = np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k
    return (V @ rotation.T) * rng.uniform(*scale, 3) + rng.uniform(-0.3, 0.3, 3)


def grid_bounds(V, pad=0.1):
    low, high = V.min(axis=0), V.max(axis=0)
    margin = pad * (high - low).max()
    return [x for a in range(3) for x in (low[a] - margin, high[a] + margin)]


class Winding(unittest.TestCase):
    """Shared voxelizers (one GL context) and the comparisons."""

    @classmethod
    def setUpClass(cls):
        vtk.vtkObject.GlobalWarningDisplayOff()  # damaged meshes warn by design
        cls.voxelizers = {backend: pipeline.create_voxelizer(backend) for backend in BACKENDS}

    def solid(self, V, F, backend, dims, bounds, axis=2, fill="winding"):
        occupancy, filt = meshes.voxelize(
            V, F, backend, fill, dims, bounds, axis, self.voxelizers[backend]
        )
        return occupancy.copy(), filt

    def reference(self, V, F, filt):
        """(|w| > 1/2, ties, GPU ties) of libigl's exact w at the centres."""
        image = filt.GetOutput()
        points = meshes.centres(image)
        w = igl.winding_number(V, F, points)
        ties = np.abs(np.abs(w) - 0.5) <= TIE
        distance, _, _ = igl.point_mesh_squared_distance(points, V, F)
        near = np.sqrt(distance) <= NEAR * min(image.GetSpacing())
        return np.abs(w) > 0.5, ties, ties | near

    def assert_same(self, mine, theirs, ties, what):
        wrong = np.flatnonzero((mine != theirs) & ~ties)
        self.assertEqual(wrong.size, 0, f"{what}: {wrong.size} voxels differ, e.g. {wrong[:5]}")

    def check_scene(self, V, F, dims, bounds, axis, what):
        """Exact = libigl off ties, GPU = exact off GPU ties; (exact, ties)."""
        exact, filt = self.solid(V, F, "exact", dims, bounds, axis)
        inside, ties, gpu_ties = self.reference(V, F, filt)
        self.assert_same(exact, inside, ties, f"{what}: exact against libigl")
        gpu, _ = self.solid(V, F, "gpu", dims, bounds, axis)
        self.assert_same(gpu, exact, gpu_ties, f"{what}: GPU against exact")
        return exact, inside, ties


@unittest.skipIf(igl is None, why_skipped())
class TestIdentity(Winding):
    """Open meshes: the occupancy is |w| > 1/2 off ties, both backends, 3 axes."""

    def open_meshes(self):
        rng = np.random.default_rng(240)
        V, F = sphere(40, 30)
        c = V[F].mean(axis=1)
        holes = (c[:, 2] > 0.35) | ((c[:, 0] > 0.3) & (np.abs(c[:, 2]) < 0.15))
        yield "sphere with two holes", V, meshes.removed(F[~holes], 0.02, rng)
        V, F = torus(32, 16)
        yield "torus cut", V, meshes.cut(V, F, axis=0, at=0.7)
        V, F = bunny()
        yield "bunny cut", V, meshes.cut(V, F, axis=1, at=0.8)
        # nested: w reaches 2 where the two open spheres overlap
        V, F = sphere(20, 12)
        inner = meshes.cut(V * 0.6, F, axis=2, at=0.8)
        yield "nested open spheres", np.vstack([V, V * 0.6]), np.vstack([F, inner + len(V)])

    def test_occupancy_is_libigl_inside_test(self):
        for name, V, F in self.open_meshes():
            bounds = grid_bounds(V)
            for axis in range(3):
                with self.subTest(mesh=name, axis=axis):
                    _, _, ties = self.check_scene(V, F, (28, 26, 30), bounds, axis, name)
                    self.assertLess(ties.sum(), 0.01 * ties.size)


@unittest.skipIf(igl is None, why_skipped())
class TestDamaged(Winding):
    """Damaged closed meshes against the undamaged mesh's solid."""

    def damaged(self, V, F, rng, cut_at):
        yield "0.1% removed", V, meshes.removed(F, 0.001, rng)
        yield "1% removed", V, meshes.removed(F, 0.01, rng)
        yield "5% removed", V, meshes.removed(F, 0.05, rng)
        if cut_at is not None:
            yield "cap cut off", V, meshes.cut(V, F, at=cut_at)
        yield "soup", *meshes.soup(V, F)
        yield "T-junction cracks", *meshes.cracked(V, F, 0.1, rng)
        Vc, Fc = meshes.cracked(V, F, 0.1, rng)
        yield "cracks and 1% removed", Vc, meshes.removed(Fc, 0.01, rng)
        yield "soup, 1% removed", *meshes.soup(V, meshes.removed(F, 0.01, rng))

    def check_damaged(self, name, V, F, dims, cut_at=0.6):
        rng = np.random.default_rng(24)
        bounds = grid_bounds(V)
        truth, _ = self.solid(V, F, "exact", dims, bounds, fill="nonzero")
        for index, (damage, Vd, Fd) in enumerate(self.damaged(V, F, rng, cut_at)):
            with self.subTest(mesh=name, damage=damage):
                axis = index % 3
                exact, inside, _ = self.check_scene(Vd, Fd, dims, bounds, axis, damage)
                wrong, igl_wrong = (int(np.count_nonzero(s != truth)) for s in (exact, inside))
                self.assertLessEqual(wrong, igl_wrong + 1e-4 * truth.sum(), damage)

    def test_bunny(self):
        self.check_damaged("bunny", *bunny(), (32, 32, 32))

    def test_sphere_and_torus(self):
        # its cap cut off: test_sphere_cut_by_centroids
        self.check_damaged("sphere", *sphere(48, 32), (28, 28, 28), cut_at=None)
        self.check_damaged("torus", *torus(32, 16), (30, 30, 16))

    # A loop that zig-zags between two rings of points (the sphere cut by
    # triangle centroids): the voxels just below its cap, w = 0.51 to 0.53.
    def test_sphere_cut_by_centroids(self):
        V, F = sphere(48, 32)
        bounds = grid_bounds(V)
        for at, axis in ((0.6, 0), (0.6, 1), (0.6, 2), (0.65, 2)):
            with self.subTest(at=at, axis=axis):
                self.check_scene(V, meshes.cut(V, F, at=at), (28, 28, 28), bounds, axis, "cut")

    # 30% of the triangles flipped: repaired to the majority before the fill.
    def test_flipped(self):
        rng = np.random.default_rng(30)
        for name, (V, F) in (("bunny", bunny()), ("sphere", sphere(48, 32))):
            bounds = grid_bounds(V)
            truth, _ = self.solid(V, F, "exact", (32, 32, 32), bounds, fill="nonzero")
            flipped = meshes.flipped(F, 0.3, rng)
            for damage, Fd in (("30% flipped", flipped), ("and 1% removed", flipped[10:])):
                for backend in BACKENDS:
                    with self.subTest(mesh=name, damage=damage, backend=backend):
                        mine, _ = self.solid(V, Fd, backend, (32, 32, 32), bounds)
                        wrong = int(np.count_nonzero(mine != truth))
                        self.assertLessEqual(wrong, 1e-4 * truth.sum())


@unittest.skipIf(igl is None, why_skipped())
class TestRandomScenes(Winding):
    """At least 200 random scenes: exact = libigl, GPU = exact, off ties."""

    SCENES = 200

    def scene(self, rng):
        parts = [sphere(*rng.integers(6, 13, 2)), box(), torus(*rng.integers(8, 15, 2))]
        V, F = np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
        for _ in range(rng.integers(1, 4)):
            Vp, Fp = parts[rng.integers(3)]
            Vp = moved(Vp, rng)
            damage = rng.integers(5)
            if damage == 1:
                Fp = meshes.removed(Fp, 0.05, rng)
            elif damage == 2:
                Fp = meshes.cut(Vp, Fp, axis=rng.integers(3), at=rng.uniform(0.5, 0.9))
            elif damage == 3:
                Vp, Fp = meshes.cracked(Vp, Fp, 0.2, rng)
            elif damage == 4:
                Vp, Fp = meshes.soup(Vp, meshes.removed(Fp, 0.02, rng))
            F = np.vstack([F, Fp + len(V)])
            V = np.vstack([V, Vp])
        return V, F

    def test_random_scenes(self):
        rng = np.random.default_rng(2024)
        for index in range(self.SCENES):
            V, F = self.scene(rng)
            if len(F) == 0:
                continue
            with self.subTest(scene=index):
                self.check_scene(V, F, (20, 20, 20), grid_bounds(V), index % 3, f"scene {index}")


@unittest.skipIf(igl is None, why_skipped())
class TestBadInput(Winding):
    """A result or a clear error, never a crash or a hang."""

    def errors(self, V, F, backend, dims=(16, 16, 16), bounds=(-1, 1, -1, 1, -1, 1)):
        """The error messages of the winding solid of (V, F), and its occupancy."""
        messages = []

        @vtk.calldata_type(vtk.VTK_STRING)
        def record(caller, event, message):
            messages.append(message)

        filt = self.voxelizers[backend]
        observers = [
            (obj, obj.AddObserver(event, record if event == "ErrorEvent" else lambda *_: None))
            for obj in (filt, filt.GetExecutive())
            for event in ("ErrorEvent", "WarningEvent")
        ]
        vtk.vtkObject.GlobalWarningDisplayOn()  # off, errors raise no events
        try:
            occupancy, _ = self.solid(V, F, backend, dims, bounds)
        finally:
            vtk.vtkObject.GlobalWarningDisplayOff()
            for obj, tag in observers:
                obj.RemoveObserver(tag)
        return messages, occupancy

    def test_one_triangle_and_sheet(self):
        V = np.array([[-0.5, -0.4, 0.1], [0.6, -0.3, 0.0], [0.0, 0.7, -0.1]])
        plane = vtk.vtkPlaneSource()
        plane.SetResolution(12, 9)
        plane.SetNormal(0.3, 0.2, 1.0)
        for name, (Vm, Fm) in (
            ("one triangle", (V, np.array([[0, 1, 2]]))),
            ("sheet", closed(plane)),
        ):
            for backend in BACKENDS:
                with self.subTest(mesh=name, backend=backend):
                    messages, occupancy = self.errors(Vm, Fm, backend)
                    self.assertEqual(messages, [])
                    self.assertEqual(int(occupancy.sum()), 0)  # |w| <= 1/2 everywhere

    def test_degenerate_triangles(self):
        V = np.array([[0.0, 0.0, 0.0], [0.5, 0.5, 0.5], [1.0, 1.0, 1.0], [0.2, 0.0, 0.0]])
        F = np.array([[0, 1, 2], [0, 0, 3], [3, 3, 3], [1, 2, 1]])
        for backend in BACKENDS:
            with self.subTest(backend=backend):
                messages, occupancy = self.errors(V, F, backend)
                self.assertEqual(int(occupancy.sum()), 0, messages)

    def test_nan_coordinates(self):
        V, F = sphere(12, 8)
        V[5] = np.nan
        for backend in BACKENDS:
            with self.subTest(backend=backend):
                messages, _ = self.errors(V, F, backend)
                self.assertTrue(
                    any("nan" in str(m).lower() or "finite" in str(m).lower() for m in messages),
                    messages,
                )

    def test_boundary_through_voxel_centres(self):
        # a box without its top: the rim lies on a plane of centres, through them
        V = np.array([[x, y, z] for z in (-0.5, 0.5) for y in (-0.5, 0.5) for x in (-0.5, 0.5)])
        quads = [(0, 2, 3, 1), (0, 1, 5, 4), (1, 3, 7, 5), (3, 2, 6, 7), (2, 0, 4, 6)]
        F = np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))])
        self.check_scene(V, F, (11, 11, 11), (-0.5, 0.5) * 3, 2, "open box on centres")

    def test_loop_of_100k_edges(self):
        source = vtk.vtkCylinderSource()  # an open tube: two loops of 100k edges
        source.SetResolution(100000)
        source.SetHeight(1.6)
        source.CappingOff()
        V, F = closed(source)
        bounds = grid_bounds(V)
        for backend in BACKENDS:
            with self.subTest(backend=backend):
                start = time.perf_counter()
                occupancy, filt = self.solid(V, F, backend, (24, 24, 24), bounds)
                seconds = time.perf_counter() - start
                print(f"100k-edge loops, {backend}: {seconds:.2f} s")
                self.assertLess(seconds, 30.0)
                self.assertEqual(filt.GetNumberOfBoundaryLoops(), 2)
                w = igl.fast_winding_number(V, F, meshes.centres(filt.GetOutput()))
                sure = np.abs(np.abs(w) - 0.5) > 1e-3  # fast_winding_number is approximate
                self.assert_same(occupancy, np.abs(w) > 0.5, ~sure, "tube")


if __name__ == "__main__":
    unittest.main()
