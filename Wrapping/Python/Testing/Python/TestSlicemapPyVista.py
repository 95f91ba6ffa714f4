# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""slicemap.pyvista in PyVista 0.43.10 (the venv of scripts/pyvista-venv.sh, made by the
ctest fixture): voxelize on pyvista's bundled meshes (ant, airplane, nut) equals the
exact filter run directly, any dataset or a file as input, typed errors, pv.wrap of
every filter output, volume() as the CLI computes it, and an off-screen screenshot
against a baseline (VTK's regression-image comparison)."""

import os
import sys

VENV = os.environ.get("SLICEMAP_PYVISTA_VENV", "")
PYTHON = os.path.join(VENV, "bin", "python")
if VENV and os.path.exists(PYTHON) and os.path.realpath(sys.prefix) != os.path.realpath(VENV):
    os.execv(PYTHON, [PYTHON] + sys.argv)  # run again inside the venv

import tempfile  # noqa: E402
import unittest  # noqa: E402

import numpy as np  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

import slicemap  # noqa: E402

try:
    import pyvista as pv
    from pyvista import examples
except ImportError:
    pv = None
HERE = os.path.dirname(os.path.abspath(__file__))
BASELINES = os.path.join(HERE, "..", "Data", "Baseline")
OUTPUT = os.environ.get("SLICEMAP_TEST_OUTPUT", ".")
DATA = os.environ.get(
    "SLICEMAP_TEST_DATA", os.path.join(HERE, "..", "..", "..", "..", "build", "Data")
)


def why_skipped():
    try:
        with open(VENV + ".unavailable") as reason:
            return reason.read().strip()
    except OSError:
        return f"pyvista does not import (venv {VENV or 'SLICEMAP_PYVISTA_VENV unset'})"


def grown(bounds, fraction=0.05):
    """`bounds` grown by `fraction` of their size on each side."""
    out = []
    for a in range(3):
        pad = fraction * (bounds[2 * a + 1] - bounds[2 * a])
        out += [bounds[2 * a] - pad, bounds[2 * a + 1] + pad]
    return out


def exact_occupancy(mesh, dims, bounds, mode):
    """The exact filter on `mesh`, straight."""
    exact = slicemap.vtkSlicemapExactVoxelizer()
    exact.SetInputData(mesh)
    exact.SetDimensions(*dims)
    exact.SetModelBounds(*bounds)
    exact.SetMode(slicemap.pipeline.MODES[mode])
    exact.Update()
    return vtk_to_numpy(exact.GetOutput().GetPointData().GetScalars())


@unittest.skipIf(pv is None, why_skipped())
class TestSlicemapPyVista(unittest.TestCase):
    def setUp(self):
        import slicemap.pyvista as smpv

        self.smpv = smpv

    def test_import_slicemap_alone_does_not_import_pyvista(self):
        import subprocess

        code = "import sys, slicemap; sys.exit('pyvista' in sys.modules)"
        self.assertEqual(subprocess.call([sys.executable, "-c", code]), 0)

    def test_bundled_meshes_equal_exact(self):
        for load in (examples.load_ant, examples.load_airplane, examples.load_nut):
            mesh = load()
            dims, bounds = (40, 33, 27), grown(mesh.bounds)
            for mode in ("conservative", "surface"):
                grid = self.smpv.voxelize(
                    mesh, dims=dims, mode=mode, backend="exact", bounds=bounds
                )
                self.assertIsInstance(grid, pv.ImageData)
                self.assertEqual(grid.dimensions, dims)
                got = np.asarray(grid["Occupancy"])
                want = exact_occupancy(mesh, dims, bounds, mode)
                self.assertGreater(int(got.sum()), 0, load.__name__)
                self.assertTrue(np.array_equal(got, want), f"{load.__name__} {mode}")
            # auto, pyvista's default, gives the same grid (exact or gpu: ties apart)
            auto = self.smpv.voxelize(mesh, dims=dims, mode="conservative", bounds=bounds)
            self.assertEqual(auto.bounds, grid.bounds)

    def test_defaults_as_every_entry_point(self):
        """No options: the voxelizer's defaults, as slicemap.simple (and so the
        CLI and ParaView, TestSlicemapFillRule) has them."""
        from slicemap.arrays import volume_array
        from slicemap.simple import Fetch, Voxelize

        camel = os.path.join(DATA, "meshes", "camel.off")
        sphere = pv.Sphere(radius=1.0, center=(0.2, 0.1, -0.3))
        opened = sphere.clip(normal="z", origin=(0.2, 0.1, 0.4))  # open at the top
        sheet = pv.Plane(i_resolution=8, j_resolution=8)  # encloses no volume
        for name, mesh, mode, fill in (
            ("camel", camel, "Solid", "NonZero"),
            ("sphere", sphere, "Solid", "NonZero"),
            ("opened", opened, "Solid", "Winding"),  # a winding solid
            ("sheet", sheet, "Conservative", "NonZero"),
        ):
            with self.subTest(mesh=name):
                grid = self.smpv.voxelize(mesh)
                vox = Voxelize(Input=mesh)
                image = Fetch(vox)
                self.assertEqual(vox.GetResolvedModeAsString(), mode)
                self.assertEqual(vox.GetResolvedFillRuleAsString(), fill)
                self.assertEqual(grid.dimensions, image.GetDimensions())
                self.assertTrue(
                    np.array_equal(
                        np.asarray(grid["Occupancy"]), volume_array(image).ravel(order="F")
                    )
                )
                if name == "camel":
                    self.assertEqual(grid.dimensions, (78, 250, 256))
                    self.assertEqual(int(grid["Occupancy"].sum()), 748275)

    def test_inputs_any_dataset_or_path(self):
        cube = pv.Cube(x_length=2.0, y_length=1.5, z_length=1.0)  # quads, closed
        solid = self.smpv.voxelize(cube, dims=24)
        total = int(solid["Occupancy"].sum())
        self.assertGreater(total, 0)
        # an unstructured grid: its outer surface
        ugrid = self.smpv.voxelize(cube.cast_to_unstructured_grid(), dims=24)
        self.assertEqual(int(ugrid["Occupancy"].sum()), total)
        path = os.path.join(tempfile.mkdtemp(dir=OUTPUT), "cube.stl")
        cube.triangulate().save(path)
        self.assertEqual(int(self.smpv.voxelize(path, dims=24)["Occupancy"].sum()), total)
        # spacing instead of dims: that voxel size, the padding voxels around
        spaced = self.smpv.voxelize(cube, spacing=0.1, padding=2)
        self.assertTrue(np.allclose(spaced.spacing, 0.1))
        self.assertEqual(spaced.dimensions, (24, 19, 14))

    def test_labels_of_a_multiblock(self):
        parts = pv.MultiBlock([pv.Sphere(center=(-0.3, 0, 0)), pv.Cube(center=(0.3, 0, 0))])
        parts.set_block_name(1, "box")
        bounds = (-1.0, 1.0, -0.7, 0.7, -0.7, 0.7)
        grid = self.smpv.voxelize(parts, dims=24, bounds=bounds, backend="exact", labels=True)
        self.assertEqual(grid.active_scalars_name, "Labels")
        self.assertEqual(list(grid.field_data["LabelNames"]), ["Block-00", "box"])
        # the later block wins (overlap 'last'); 'first' gives the sphere what they share
        first = self.smpv.voxelize(
            parts, dims=24, bounds=bounds, backend="exact", labels=True, overlap="first"
        )
        contested = int(grid.field_data["ContestedVoxels"][0])
        self.assertGreater(contested, 0)
        counts = grid.field_data["LabelVoxelCounts"]
        self.assertEqual(int(first.field_data["LabelVoxelCounts"][0]), counts[0] + contested)
        np.testing.assert_array_equal(grid["Occupancy"], grid["Labels"] > 0)
        with self.assertRaises(ValueError) as caught:
            self.smpv.voxelize(parts, labels=True, overlap="priority=")
        self.assertIn("overlap", str(caught.exception))

    def test_typed_errors_before_work(self):
        sphere = pv.Sphere()
        cases = [
            (TypeError, "mesh", dict(mesh=42)),
            (FileNotFoundError, "mesh", dict(mesh="/nonexistent/x.stl")),
            (ValueError, "mesh", dict(mesh=pv.PolyData())),
            (TypeError, "dims", dict(mesh=sphere, dims="32")),
            (ValueError, "dims", dict(mesh=sphere, dims=(32, 0, 32))),
            (ValueError, "dims or spacing", dict(mesh=sphere, dims=8, spacing=0.1)),
            (ValueError, "spacing", dict(mesh=sphere, spacing=-1.0)),
            (ValueError, "mode", dict(mesh=sphere, mode="fluffy")),
            (ValueError, "fill", dict(mesh=sphere, fill="even")),
            (ValueError, "fill", dict(mesh=sphere, fill="windng")),
            (ValueError, "backend", dict(mesh=sphere, backend="cuda")),
            (ValueError, "bounds", dict(mesh=sphere, bounds=(1, 0, 0, 1, 0, 1))),
            (ValueError, "padding", dict(mesh=sphere, padding=-1)),
            (TypeError, "progress_bar", dict(mesh=sphere, progress_bar="yes")),
            (TypeError, "attributes", dict(mesh=sphere, attributes=[1])),
            (ValueError, "attribute_reduction", dict(mesh=sphere, attribute_reduction="mode")),
            (TypeError, "attribute_fill", dict(mesh=sphere, attribute_fill="0")),
        ]
        for error, name, kwargs in cases:
            with self.assertRaises(error, msg=name) as caught:
                self.smpv.voxelize(**kwargs)
            self.assertIn(name, str(caught.exception))

    def test_attributes(self):
        """A point array of the mesh carried into the shell: the filter's own."""
        mesh = pv.Sphere()
        mesh["Height"] = mesh.points[:, 2]
        dims, bounds = (20, 18, 16), grown(mesh.bounds)
        grid = self.smpv.voxelize(
            mesh,
            dims=dims,
            bounds=bounds,
            backend="exact",
            attributes=["Height"],
            attribute_reduction="max",
            attribute_fill=-5.0,
        )
        exact = slicemap.vtkSlicemapExactVoxelizer()
        exact.SetInputData(mesh)
        exact.SetDimensions(*dims)
        exact.SetModelBounds(*bounds)
        exact.AddAttributeArray("Height")
        exact.SetAttributeReductionToMax()
        exact.SetAttributeFillValue(-5.0)
        exact.Update()
        want = vtk_to_numpy(exact.GetOutput().GetPointData().GetArray("Height"))
        self.assertTrue(np.array_equal(np.asarray(grid["Height"]), want))
        self.assertGreater(int((want > -5.0).sum()), 0)

    def test_fraction(self):
        """voxelize(..., fraction=True): the exact backend's VolumeFraction."""
        mesh = pv.Sphere(radius=1.0, theta_resolution=24, phi_resolution=18)
        bounds = grown(mesh.bounds)
        grid = self.smpv.voxelize(mesh, dims=20, bounds=bounds, backend="exact", fraction=True)
        exact = slicemap.vtkSlicemapExactVoxelizer()
        exact.SetInputData(mesh)
        exact.SetDimensions(20, 20, 20)
        exact.SetModelBounds(*bounds)
        exact.GenerateVolumeFractionOn()
        exact.Update()
        want = vtk_to_numpy(exact.GetOutput().GetPointData().GetArray("VolumeFraction"))
        self.assertTrue(np.array_equal(np.asarray(grid["VolumeFraction"]), want))
        voxel = float(np.prod(grid.spacing))
        self.assertAlmostEqual(float(want.astype(float).sum()) * voxel / mesh.volume, 1.0, 6)
        with self.assertRaisesRegex(TypeError, "fraction must be True or False"):
            self.smpv.voxelize(mesh, dims=8, fraction="yes")
        # with labels: the fraction of each voxel's own label's part, each part's volume
        parts = pv.MultiBlock([mesh, pv.Sphere(radius=0.6, center=(0.9, 0, 0))])
        both = (-1.2, 1.6, -1.2, 1.2, -1.2, 1.2)
        grid = self.smpv.voxelize(
            parts, dims=20, bounds=both, backend="exact", labels=True, fraction=True
        )
        exact.SetInputData(parts)
        exact.SetModelBounds(*both)
        exact.SetLabelSourceToBlocks()
        exact.Update()
        want = vtk_to_numpy(exact.GetOutput().GetPointData().GetArray("VolumeFraction"))
        self.assertTrue(np.array_equal(np.asarray(grid["VolumeFraction"]), want))
        volumes = grid.field_data["LabelFractionVolumes"]
        for volume, part in zip(volumes, parts):
            self.assertAlmostEqual(volume / part.volume, 1.0, 9)

    def test_distance(self):
        mesh = pv.Sphere(radius=1.0, theta_resolution=32, phi_resolution=32)
        dims, bounds = (20, 18, 16), grown(mesh.bounds)
        grid = self.smpv.voxelize(
            mesh, dims=dims, bounds=bounds, backend="exact", distance=True, band=2
        )
        exact = slicemap.vtkSlicemapExactVoxelizer()
        exact.SetInputData(mesh)
        exact.SetDimensions(*dims)
        exact.SetModelBounds(*bounds)
        exact.GenerateSignedDistanceOn()
        exact.SetDistanceBand(2)
        exact.Update()
        want = vtk_to_numpy(exact.GetOutput().GetPointData().GetArray("SignedDistance"))
        self.assertTrue(np.array_equal(np.asarray(grid["SignedDistance"]), want))
        self.assertTrue(np.array_equal(np.signbit(want), np.asarray(grid["Occupancy"]) == 1))
        with self.assertRaisesRegex(ValueError, "distance: a distance needs a sign"):
            self.smpv.voxelize(mesh, dims=8, mode="surface", distance=True)
        with self.assertRaisesRegex(ValueError, "band 0 must be > 0 voxels"):
            self.smpv.voxelize(mesh, dims=8, distance=True, band=0)

    def test_wrap_every_filter_output(self):
        sphere = slicemap.simple.Sphere(Radius=1.0)
        for cls in (slicemap.vtkSlicemapVoxelizer, slicemap.vtkSlicemapExactVoxelizer):
            voxelizer = cls()
            voxelizer.SetInputConnection(sphere.GetOutputPort())
            voxelizer.SetDimensions(16, 16, 16)
            voxelizer.SetModeToSolid()
            voxelizer.SetGeneratePackedSlicemap(True)
            voxelizer.Update()
            self.assertIsInstance(pv.wrap(voxelizer.GetOutput()), pv.ImageData)
            packed = pv.wrap(voxelizer.GetOutputDataObject(1))
            self.assertIsInstance(packed, pv.ImageData)
            self.assertGreater(packed.n_points, 0)
            voxelizer.SetGridType(voxelizer.ADAPTIVE_GRID)
            voxelizer.Update()
            adaptive = pv.wrap(voxelizer.GetAdaptiveOutput())
            self.assertIsInstance(adaptive, pv.StructuredGrid)
            self.assertGreater(adaptive.n_points, 0)
        reader = slicemap.vtkSlicemapOFFReader()
        reader.SetFileName(os.path.join(DATA, "meshes", "bunny00.off"))
        reader.Update()
        bunny = pv.wrap(reader.GetOutput())
        self.assertIsInstance(bunny, pv.PolyData)
        self.assertEqual(bunny.n_cells, 75408)
        path = os.path.join(tempfile.mkdtemp(dir=OUTPUT), "ball.vdb")
        slicemap.simple.SaveData(
            path,
            Input=slicemap.simple.Voxelize(
                Input=sphere,
                Dimensions=[16, 16, 16],
                Mode="Solid",
                FillRule="Parity",
                Backend="Exact",
            ),
        )
        vdb = slicemap.vtkSlicemapOpenVDBReader()
        vdb.SetFileName(path)
        vdb.Update()
        self.assertIsInstance(pv.wrap(vdb.GetOutput()), pv.ImageData)

    def test_volume_as_the_command_line(self):
        from slicemap.volume import estimate_volume

        cube = pv.Cube(x_length=2.0, y_length=1.5, z_length=1.0).triangulate()
        result = self.smpv.volume(cube, dims=32, backend="exact")
        self.assertLessEqual(result["lower"], 3.0)
        self.assertGreaterEqual(result["upper"], 3.0)
        self.assertTrue(result["guaranteed"])
        same = estimate_volume(cube, [32, 32, 32], "exact")
        self.assertEqual(result["volume"], same["volume"])
        with self.assertRaises(TypeError):
            self.smpv.volume(cube, allow_open="no")
        # the winding rule: nonzero on a closed mesh, bit for bit
        winding = self.smpv.voxelize(cube, dims=24, fill="winding", backend="exact")
        nonzero = self.smpv.voxelize(cube, dims=24, fill="nonzero", backend="exact")
        self.assertTrue(np.array_equal(winding["Occupancy"], nonzero["Occupancy"]))
        # an open mesh: its winding solid's volume, not guaranteed; nonzero refuses it
        opened = pv.Sphere(radius=1.0).clip(normal="z", origin=(0, 0, 0.6))
        result = self.smpv.volume(opened, dims=32, backend="exact")
        self.assertFalse(result["guaranteed"])
        self.assertEqual((result["fill"], result["boundary_loops"]), ("winding", 1))
        self.assertGreater(result["open_edges"], 0)
        with self.assertRaises(RuntimeError):
            self.smpv.volume(opened, dims=32, fill="nonzero", backend="exact")
        with self.assertRaises(ValueError):
            self.smpv.volume(opened, fill="windng")

    def test_readme_example(self):
        # docs/pyvista.md's example, line for line (TestSlicemapReadme checks the excerpt)
        import pyvista as pv
        from pyvista import examples

        from slicemap.pyvista import volume, voxelize

        grid = voxelize(examples.load_nut(), dims=64)  # closed: a nonzero solid; a pv.ImageData
        voxels = grid.threshold(0.5, scalars="Occupancy")  # then any pyvista filter
        ball = volume(pv.Sphere(radius=1.0, theta_resolution=64, phi_resolution=64), dims=64)
        print(
            f"{voxels.n_cells} cells; sphere volume {ball['volume']:.3f} "
            f"in [{ball['lower']:.3f}, {ball['upper']:.3f}]"
        )
        self.assertGreater(voxels.n_cells, 0)
        self.assertLess(ball["lower"], 4 / 3 * np.pi)
        self.assertGreater(ball["upper"], 4.1)

    def test_screenshot_baseline(self):
        from vtkmodules.vtkTestingRendering import vtkTesting

        grid = self.smpv.voxelize(
            examples.load_nut(), dims=48, mode="conservative", backend="exact"
        )
        voxels = grid.threshold(0.5, scalars="Occupancy")
        plotter = pv.Plotter(off_screen=True, window_size=(300, 300))
        plotter.add_mesh(voxels, color="tan", show_edges=False)
        plotter.camera_position = "iso"
        plotter.reset_camera()
        plotter.render()
        testing = vtkTesting()
        for arg in ("-V", os.path.join(BASELINES, "TestSlicemapPyVista.png"), "-T", OUTPUT):
            testing.AddArgument(arg)
        testing.SetRenderWindow(plotter.ren_win)
        self.assertEqual(testing.RegressionTest(0.05), vtkTesting.PASSED)
        plotter.close()


if __name__ == "__main__":
    unittest.main()
