# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Volumes outside VTK: the command line's .vdb/.npy/.raw outputs (read back
against .vti, and by OpenVDB's own vdb_print), numpy views without copies,
pyvista, and the runnable examples of slicemap.simple/arrays/formats."""

import doctest
import json
import os
import re
import shutil
import subprocess
import tempfile
import unittest

import numpy

import slicemap
import slicemap.arrays
import slicemap.formats
import slicemap.simple
from slicemap.arrays import image_from_array, volume_array
from slicemap.formats import FormatError, read_volume, write_volume

from slicemap_test_helpers import TemporaryDirectoryTestCase
from slicemap_test_helpers import run_slicemap as slicemap_cli

DATA = os.environ.get("SLICEMAP_TEST_DATA", "")
BUNNY = os.path.join(DATA, "meshes", "bunny00.off")
ELEPHANT = os.path.join(DATA, "meshes", "elephant.off")


def vdb_active_voxels(path):
    """Active voxels of the file's grids as OpenVDB's vdb_print -l reports them."""
    run = subprocess.run(["vdb_print", "-l", path], capture_output=True, text=True, timeout=60)
    if run.returncode != 0:
        raise AssertionError(f"vdb_print failed on {path}: {run.stderr}")
    counts = re.findall(r"Number of active voxels:\s*([\d,]+)", run.stdout)
    if not counts:
        raise AssertionError(f"vdb_print printed no active voxel count:\n{run.stdout}")
    return sum(int(c.replace(",", "")) for c in counts), run.stdout


class TestFormats(TemporaryDirectoryTestCase):
    def assertSameVolume(self, reference, other, what, geometry=True):
        self.assertEqual(other.GetDimensions(), reference.GetDimensions(), what)
        if geometry:
            self.assertEqual(other.GetOrigin(), reference.GetOrigin(), what)
            self.assertEqual(other.GetSpacing(), reference.GetSpacing(), what)
        a, b = volume_array(reference), volume_array(other)
        self.assertEqual(b.dtype, a.dtype, what)
        self.assertTrue(numpy.array_equal(a, b), what)

    @unittest.skipUnless(shutil.which("vdb_print"), "vdb_print (libopenvdb-tools) not installed")
    def test_cli_outputs_agree_and_vdb_print_reads_ours(self):
        # The GPU on a real mesh (solid, slicing along y, where it equals the
        # exact reference on this grid) into every format, and the exact
        # reference into .vti.
        common = [BUNNY, "--dims", "97", "64", "80", "--mode", "solid", "--axis", "y", "--stats"]
        code, stdout, stderr = slicemap_cli(
            "voxelize", *common, "--backend", "exact", "-o", self.path("exact.vti")
        )
        self.assertEqual(code, 0, stderr)
        exact_count = json.loads(stdout.strip().splitlines()[-1])["occupied_voxels"]
        exact = read_volume(self.path("exact.vti"))
        self.assertEqual(int(volume_array(exact).sum()), exact_count)
        for name, extra in (
            ("gpu.vdb", []),
            ("gpu-fog.vdb", ["--vdb-grid", "fog"]),
            ("gpu.npy", []),
            ("gpu.raw", []),
            ("gpu.vti", []),
        ):
            code, stdout, stderr = slicemap_cli("voxelize", *common, *extra, "-o", self.path(name))
            self.assertEqual(code, 0, f"{name}: {stderr}")
            stats = json.loads(stdout.strip().splitlines()[-1])
            self.assertEqual(stats["occupied_voxels"], exact_count, name)
            back = read_volume(self.path(name))
            self.assertSameVolume(exact, back, name, geometry=not name.endswith(".npy"))
            if name.endswith(".vdb"):
                active, text = vdb_active_voxels(self.path(name))
                self.assertEqual(active, exact_count, f"{name}: vdb_print says\n{text}")
                self.assertIn("Occupancy", text)
                self.assertIn("float" if "fog" in name else "bool", text)
        with open(self.path("gpu.raw.json")) as stream:
            side = json.load(stream)
        self.assertEqual(side["dims"], [97, 64, 80])
        self.assertEqual(side["spacing"], list(exact.GetSpacing()))
        self.assertEqual(side["origin"], list(exact.GetOrigin()))
        self.assertEqual((side["dtype"], side["mode"], side["axis"]), ("|u1", "solid", "y"))
        self.assertEqual(os.path.getsize(self.path("gpu.raw")), 97 * 64 * 80)
        raw = numpy.fromfile(self.path("gpu.raw"), side["dtype"]).reshape(side["dims"], order="F")
        self.assertTrue(numpy.array_equal(raw, volume_array(exact)))
        npy = numpy.load(self.path("gpu.npy"))
        self.assertEqual(npy.shape, (97, 64, 80))
        self.assertTrue(numpy.array_equal(npy, volume_array(exact)))
        self.assertEqual([f for f in os.listdir(self.dir) if f.startswith(".slicemap-")], [])

    def test_bad_outputs(self):
        code, _, stderr = slicemap_cli("voxelize", BUNNY, "-o", self.path("x.txt"))
        self.assertEqual(code, 2)
        self.assertIn(".vdb", stderr)
        code, _, stderr = slicemap_cli("voxelize", BUNNY, "-o", self.path("none/x.vdb"))
        self.assertEqual(code, 1)
        self.assertIn("does not exist", stderr)
        self.assertNotIn("Traceback", stderr)
        image = image_from_array(numpy.ones((3, 3, 3), numpy.uint8))
        with self.assertRaises(FormatError):
            write_volume(image, self.path("x.vdb"), grid_type="level set")
        with self.assertRaises(FormatError):
            read_volume(self.path("missing.vdb"))
        with open(self.path("junk.vdb"), "w") as stream:
            stream.write("not a vdb")
        with self.assertRaisesRegex(FormatError, "cannot read"):
            read_volume(self.path("junk.vdb"))
        numpy.ones(8, numpy.uint8).tofile(self.path("orphan.raw"))
        with self.assertRaisesRegex(FormatError, "sidecar"):
            read_volume(self.path("orphan.raw"))


class TestNumpy(unittest.TestCase):
    def test_views_share_memory_with_vtk(self):
        mesh = slicemap.simple.OpenDataFile(ELEPHANT)
        exact = slicemap.simple.Voxelize(
            Input=mesh, Dimensions=[40, 50, 60], Mode="Solid", FillRule="Parity", Backend="Exact"
        )
        image = slicemap.simple.Fetch(exact)
        scalars = image.GetPointData().GetScalars()
        view = volume_array(image)
        self.assertEqual(view.shape, (40, 50, 60))
        self.assertEqual(
            view.__array_interface__["data"][0], int(scalars.GetVoidPointer(0).split("_")[1], 16)
        )
        self.assertEqual(int(view.sum()), exact.GetNumberOfOccupiedVoxels())
        # [i, j, k] is VTK's point (i, j, k): compare with VTK's own indexing.
        rng = numpy.random.default_rng(5)
        for i, j, k in rng.integers(0, (40, 50, 60), size=(200, 3)):
            self.assertEqual(
                view[i, j, k], image.GetScalarComponentAsDouble(int(i), int(j), int(k), 0)
            )
        view[1, 2, 3] = 7  # writes go to VTK's array
        self.assertEqual(image.GetScalarComponentAsDouble(1, 2, 3, 0), 7)
        back = image_from_array(view, spacing=image.GetSpacing(), origin=image.GetOrigin())
        self.assertTrue(numpy.shares_memory(volume_array(back), view))
        # The GPU on the same grid, through numpy: equal to the exact reference
        # but for ties (none on this grid).
        gpu = slicemap.simple.Fetch(
            slicemap.simple.Voxelize(
                Input=mesh, Dimensions=[40, 50, 60], Mode="Solid", FillRule="Parity"
            )
        )
        view[1, 2, 3] = volume_array(gpu)[1, 2, 3]
        self.assertEqual(int(numpy.count_nonzero(volume_array(gpu) != view)), 0)

    def test_pyvista_wrap(self):
        try:
            import pyvista
        except ImportError:
            self.skipTest(
                "pyvista is not installed (its wheels bring their own VTK, which "
                "conflicts with Debian's); outputs are plain vtkImageData"
            )
        image = slicemap.simple.Fetch(
            slicemap.simple.Voxelize(
                Input=slicemap.simple.Sphere(), Dimensions=[8, 8, 8], Mode="Surface"
            )
        )
        wrapped = pyvista.wrap(image)
        self.assertEqual(tuple(wrapped.dimensions), (8, 8, 8))
        self.assertTrue(
            numpy.array_equal(wrapped.point_data["Occupancy"], volume_array(image).ravel(order="F"))
        )


class TestSimple(unittest.TestCase):
    def test_typed_errors_before_work(self):
        from slicemap.simple import OpenDataFile, SaveData, Voxelize

        with self.assertRaises(FileNotFoundError):
            OpenDataFile("/nonexistent/mesh.off")
        with self.assertRaises(ValueError):
            OpenDataFile(BUNNY + ".docx")
        sphere = slicemap.simple.Sphere()
        with self.assertRaisesRegex(ValueError, "Mode"):
            Voxelize(Input=sphere, Mode="Volume")
        with self.assertRaisesRegex(ValueError, "Dimensions"):
            Voxelize(Input=sphere, Dimensions=[8, 0, 8])
        with self.assertRaisesRegex(TypeError, "integers"):
            Voxelize(Input=sphere, Dimensions=[8, 8.5, 8])
        with self.assertRaisesRegex(ValueError, "ModelBounds"):
            Voxelize(Input=sphere, ModelBounds=[1, 0, 0, 1, 0, 1])
        with self.assertRaisesRegex(TypeError, "Input"):
            Voxelize(Input=42)
        with self.assertRaises(ValueError):
            SaveData("out.png", Input=sphere)
        with self.assertRaises(TypeError):
            SaveData(os.path.join(tempfile.gettempdir(), "mesh.vdb"), Input=sphere)

    def test_every_filter_property(self):
        """Voxelize takes the filters' properties as keywords: Conservative mode,
        GridType, FuseAxes, BoundsPadding, SlicingAxis; bad values are typed errors."""
        from slicemap.pipeline import GRIDS, MODES
        from slicemap.simple import Fetch, Sphere, Voxelize

        sphere = Sphere(Radius=1.0, Resolution=24)
        vox = Voxelize(
            Input=sphere,
            Dimensions=[16, 16, 16],
            Mode="Conservative",
            FuseAxes=True,
            BoundsPadding=2,
            SlicingAxis="X",
        )
        self.assertEqual(
            (vox.GetMode(), vox.GetFuseAxes(), vox.GetBoundsPadding(), vox.GetSlicingAxis()),
            (MODES["conservative"], 1, 2.0, 0),
        )
        self.assertGreater(Fetch(vox).GetNumberOfPoints(), 0)
        adaptive = Voxelize(
            Input=sphere,
            Dimensions=[16, 16, 16],
            Mode="Solid",
            FillRule="Parity",
            GridType="Adaptive",
        )
        self.assertEqual(adaptive.GetGridType(), GRIDS["adaptive"])
        Fetch(adaptive)
        self.assertGreater(adaptive.GetAdaptiveOutput().GetNumberOfPoints(), 0)
        for keywords, error, message in (
            ({"Dimensions": "abc"}, TypeError, "not a string"),
            ({"Dimensions": [8, "8", 8]}, TypeError, "numbers"),
            ({"GridType": "Deformed"}, ValueError, "GridType"),
            ({"BoundsPadding": -1}, ValueError, "BoundsPadding"),
            ({"BoundsPadding": "1"}, TypeError, "BoundsPadding"),
            ({"FuseAxes": "yes"}, TypeError, "FuseAxes"),
        ):
            with self.subTest(keywords=keywords):
                with self.assertRaisesRegex(error, message):
                    Voxelize(Input=sphere, **keywords)

    def test_pipeline_errors_raise(self):
        bad = tempfile.NamedTemporaryFile(suffix=".off", delete=False)
        bad.write(b"OFF\n3 1 0\n0 0 0\n1 0 0\n")
        bad.close()
        try:
            vox = slicemap.simple.Voxelize(Input=bad.name, Dimensions=[8, 8, 8])
            with self.assertRaises(RuntimeError):
                slicemap.simple.Fetch(vox)
        finally:
            os.unlink(bad.name)

    def test_examples(self):
        for module in (slicemap.simple, slicemap.arrays, slicemap.formats):
            result = doctest.testmod(module, optionflags=doctest.ELLIPSIS)
            self.assertGreater(result.attempted, 5, module.__name__)
            self.assertEqual(result.failed, 0, module.__name__)


class TestHeadlessWindow(unittest.TestCase):
    def test_render_window_without_display(self):
        """Without $DISPLAY, vtk.vtkRenderWindow() after `import slicemap` is an EGL
        window that renders (VTK's X window would abort the process)."""
        script = (
            "import vtk, slicemap\n"
            "window = vtk.vtkRenderWindow()\n"
            "renderer = vtk.vtkRenderer()\n"
            "actor = vtk.vtkActor()\n"
            "mapper = vtk.vtkPolyDataMapper()\n"
            "sphere = vtk.vtkSphereSource()  # referenced: VTK 9.1 crashes on a temporary\n"
            "mapper.SetInputConnection(sphere.GetOutputPort())\n"
            "actor.SetMapper(mapper); renderer.AddActor(actor)\n"
            "window.SetOffScreenRendering(1); window.SetSize(64, 48)\n"
            "window.AddRenderer(renderer)\n"
            "renderer.SetPass(slicemap.vtkSlicemapTransmittancePass())\n"
            "window.Render()\n"
            "grab = vtk.vtkWindowToImageFilter(); grab.SetInput(window); grab.Update()\n"
            "print(window.GetClassName(), slicemap.vtkSlicemapHeadlessFactory.IsInstalled(),\n"
            "      grab.GetOutput().GetPointData().GetScalars().GetRange(0)[1])\n"
        )
        env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
        run = subprocess.run(
            ["/usr/bin/python3", "-c", script], env=env, capture_output=True, text=True, timeout=300
        )
        self.assertEqual(run.returncode, 0, run.stderr)
        name, installed, brightest = run.stdout.split()
        self.assertEqual((name, installed), ("vtkSlicemapEGLRenderWindow", "True"))
        self.assertGreater(float(brightest), 0)  # the sphere was drawn
        if os.environ.get("DISPLAY"):  # with a display nothing changes
            run = subprocess.run(
                [
                    "/usr/bin/python3",
                    "-c",
                    "import vtk, slicemap\nprint(vtk.vtkRenderWindow().GetClassName())",
                ],
                capture_output=True,
                text=True,
                timeout=300,
            )
            self.assertEqual(run.stdout.strip(), "vtkXOpenGLRenderWindow", run.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
